// Reads whitespace-separated numeric tables written by the decks (LIGGGHTS `print`/`fix print`):
// lines starting with '#' are comments; every other line must hold exactly `columns` finite
// numbers. A truncated or malformed file is an error that names the file and the line, never a
// silent skip.
#ifndef LIGGGHTS_ROUGH_TABLE_READER_H
#define LIGGGHTS_ROUGH_TABLE_READER_H

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/strict.h"

namespace table {

struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline std::vector<std::vector<double>> read(const std::string &path, std::size_t columns,
                                             std::size_t min_rows = 1) {
  std::ifstream in = strict::open_complete<FormatError>(path);
  std::vector<std::vector<double>> rows;
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream fields(line);
    std::vector<double> row;
    std::string field;
    while (fields >> field) {
      double v = 0;
      if (!strict::parse_double(field, v))
        throw FormatError(path + ":" + std::to_string(number) + ": '" + strict::printable(field) +
                          "' is not a finite number below 1e100");
      row.push_back(v);
    }
    if (row.size() != columns)
      throw FormatError(path + ":" + std::to_string(number) + ": expected " +
                        std::to_string(columns) + " columns, found " + std::to_string(row.size()) +
                        " (truncated or malformed line)");
    rows.push_back(row);
  }
  if (rows.size() < min_rows)
    throw FormatError(path + ": " + std::to_string(rows.size()) + " data rows, at least " +
                      std::to_string(min_rows) + " needed");
  return rows;
}

}  // namespace table

#endif
