// A state's row in a table keyed by packing, S_q and sigma' (results.csv of study-plan collect, g0.csv
// of g0-table): the one lookup of the tools that set studies side by side. Numbers are compared to 1e-9
// relative, since each table writes them in its own format.
#ifndef LIGGGHTS_ROUGH_RESULTS_ROWS_H
#define LIGGGHTS_ROUGH_RESULTS_ROWS_H

#include <cmath>
#include <string>

#include "common/csv_reader.h"

namespace study {

inline bool same_number(double a, double b) {
  return std::fabs(a - b) <= 1e-9 * std::fmax(std::fabs(a), std::fabs(b));
}

// the row of t with this packing, S_q (and sigma', when given); -1 when there is none
inline long row_of(const csv::Table &t, const std::string &packing, double S_q,
                   const double *sigma) {
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (t.text(i, "packing") == packing && same_number(t.number(i, "S_q"), S_q) &&
        (!sigma || same_number(t.number(i, "sigma"), *sigma)))
      return static_cast<long>(i);
  return -1;
}

}  // namespace study

#endif
