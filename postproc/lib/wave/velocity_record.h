// One method's velocity from a wave run's PREFIX.velocity.csv (wave-velocity: columns method,
// status, V_m_per_s), NaN when the method had no answer; and the text of a table cell (empty for
// NaN). The one reader of velocity records for the tools that combine runs.
#ifndef LIGGGHTS_ROUGH_VELOCITY_RECORD_H
#define LIGGGHTS_ROUGH_VELOCITY_RECORD_H

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "common/csv_reader.h"

namespace wave {

// the row of the method (an error when the record has none)
inline std::size_t velocity_row(const csv::Table &t, const std::string &method) {
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (t.text(r, "method") == method) return r;
  throw std::runtime_error(t.path() + ": no row for method '" + method + "'");
}
inline double velocity_of(const csv::Table &t, const std::string &method) {
  const std::size_t r = velocity_row(t, method);
  return t.text(r, "status") == "ok" ? t.number(r, "V_m_per_s") : NAN;
}
// the velocity as the record writes it (every digit kept), empty without an answer
inline std::string velocity_text_of(const csv::Table &t, const std::string &method) {
  const std::size_t r = velocity_row(t, method);
  return t.text(r, "status") == "ok" ? t.text(r, "V_m_per_s") : "";
}
inline double velocity_of(const std::string &prefix, const std::string &method) {
  return velocity_of(csv::Table(prefix + ".velocity.csv"), method);
}

inline std::string cell(double v, const char *format = "%.6g") {
  if (!std::isfinite(v)) return "";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

}  // namespace wave

#endif
