// Numbers as they appear in file names and manifests: the shortest text that reads back to the same
// double, in exponent form without padding ("1e5", "5e-7", "0"), so that a name made from a study
// file and one made from the command line agree.
#ifndef LIGGGHTS_ROUGH_STUDY_NAMES_H
#define LIGGGHTS_ROUGH_STUDY_NAMES_H

#include <cstdio>
#include <cstdlib>
#include <string>

#include "material.h"

namespace study {

inline std::string short_number(double v) {
  if (v == 0.0) return "0";
  char buffer[48];
  for (int precision = 0; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*e", precision, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  std::string text(buffer);
  const std::size_t e = text.find('e');
  std::string mantissa = text.substr(0, e), exponent = text.substr(e + 1);
  if (mantissa.find('.') != std::string::npos) {
    while (mantissa.back() == '0') mantissa.pop_back();
    if (mantissa.back() == '.') mantissa.pop_back();
  }
  const bool negative = exponent[0] == '-';
  std::size_t first = exponent.find_first_not_of("+-0");
  exponent = first == std::string::npos ? "0" : exponent.substr(first);
  return mantissa + "e" + (negative ? "-" : "") + exponent;
}

// A number in a message: six significant digits, as a person writes it ("0.5", "2.5e+10").
inline std::string readable(double v) { return rough::Material::number(v); }  // one formatting rule

// Full precision for include files and manifests (reads back exactly).
inline std::string exact_number(double v) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace study

#endif
