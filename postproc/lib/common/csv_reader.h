// Reads the one-header CSV files the postprocessors write (e.g. PREFIX.summary.csv of a state) by
// column name. Missing files, columns or non-numeric cells are errors that name the file and the
// column.
#ifndef LIGGGHTS_ROUGH_CSV_READER_H
#define LIGGGHTS_ROUGH_CSV_READER_H

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/strict.h"

namespace csv {

struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline std::vector<std::string> split(const std::string &line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

class Table {
 public:
  explicit Table(const std::string &path) : path_(path) {
    std::ifstream in = strict::open_complete<FormatError>(path);
    std::string line;
    if (!std::getline(in, line)) throw FormatError(path + ": empty file");
    header_ = split(line);
    for (std::size_t a = 0; a < header_.size(); ++a)
      for (std::size_t b = a + 1; b < header_.size(); ++b)
        if (header_[a] == header_[b])
          throw FormatError(path + ": column '" + header_[a] + "' named twice in the header");
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      rows_.push_back(split(line));
      if (rows_.back().size() != header_.size())
        throw FormatError(path + ": row " + std::to_string(rows_.size()) + " has " +
                          std::to_string(rows_.back().size()) + " cells, the header " +
                          std::to_string(header_.size()) + " (truncated?)");
    }
    if (rows_.empty()) throw FormatError(path + ": no data rows");
  }
  std::size_t rows() const { return rows_.size(); }
  const std::string &path() const { return path_; }
  std::size_t columns() const { return header_.size(); }
  const std::vector<std::string> &header() const { return header_; }
  const std::vector<std::string> &cells(std::size_t row) const { return rows_.at(row); }
  std::size_t column(const std::string &name) const {
    for (std::size_t c = 0; c < header_.size(); ++c)
      if (header_[c] == name) return c;
    throw FormatError(path_ + ": no column '" + name + "'");
  }
  std::string text(std::size_t row, const std::string &name) const {
    if (row >= rows_.size())
      throw FormatError(path_ + ": no data row " + std::to_string(row + 1) + " (" +
                        std::to_string(rows_.size()) + " rows)");
    return rows_[row][column(name)];
  }
  // an empty cell is a value the writer had no answer for (NaN); any other text must be a number
  double number_or_nan(std::size_t row, const std::string &name) const {
    return text(row, name).empty() ? NAN : number(row, name);
  }
  double number(std::size_t row, const std::string &name) const {
    return number_at(row, column(name));
  }
  // the same by the column's index (a table read column by column without looking names up)
  double number_at(std::size_t row, std::size_t column) const {
    if (row >= rows_.size())
      throw FormatError(path_ + ": no data row " + std::to_string(row + 1) + " (" +
                        std::to_string(rows_.size()) + " rows)");
    const std::string &t = rows_[row].at(column);
    double v = 0;
    if (!strict::parse_double(t, v))
      throw FormatError(path_ + ": row " + std::to_string(row + 1) + ", column '" +
                        header_.at(column) + "' is not a finite number below 1e100: '" +
                        strict::printable(t) + "'");
    return v;
  }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace csv

#endif
