// Numbers into table cells and figure labels through one printf format; a value that is not finite
// (a method without an answer) is an empty cell.
#ifndef LIGGGHTS_ROUGH_FORMAT_H
#define LIGGGHTS_ROUGH_FORMAT_H

#include <cmath>
#include <cstdio>
#include <string>

namespace format {

inline std::string cell(double v, const char *fmt = "%.6g") {
  if (!std::isfinite(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, fmt, v);
  return b;
}

}  // namespace format

#endif
