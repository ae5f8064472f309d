// Reads LIGGGHTS/LAMMPS text dumps (`dump custom`, `write_dump ... custom`, `dump local`) into
// plain structs: every frame's time step, box and ATOMS columns. A truncated or malformed file is
// an error naming the file and line, never a silently shorter frame: every number is its whole token
// (common/strict.h), every atom line holds exactly the header's columns, the declared count is read,
// and a last line without its newline is a cut file.
#ifndef LIGGGHTS_ROUGH_DUMP_READER_H
#define LIGGGHTS_ROUGH_DUMP_READER_H

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/strict.h"

namespace dump {

struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Frame {
  std::string source;  // file and line of the frame's ATOMS header, for messages
  long step = 0;
  double box[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  std::vector<std::string> columns;
  std::vector<std::vector<double>> atoms;  // one row per atom (or local entry), in `columns` order

  int column(const std::string &name) const {
    auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) {
      std::string names;
      for (const auto &c : columns) names += " " + c;
      throw FormatError(source + ": dump has no column '" + name + "' (columns:" + names + ")");
    }
    return static_cast<int>(it - columns.begin());
  }
};

inline std::vector<Frame> read(const std::string &path) {
  std::ifstream in = strict::open_complete<FormatError>(path);
  std::vector<Frame> frames;
  std::string line;
  long number = 0;
  const auto next = [&](const char *what) -> std::string {
    if (!std::getline(in, line))
      throw FormatError(path + ": truncated after line " + std::to_string(number) + " (expected " +
                        what + ")");
    ++number;
    return line;
  };
  const auto expect_item = [&](const std::string &item) {
    const std::string l = next(item.c_str());
    if (l.rfind("ITEM: " + item, 0) != 0)
      throw FormatError(path + ":" + std::to_string(number) + ": expected 'ITEM: " + item +
                        "', found '" + l + "'");
    return l;
  };
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (line.rfind("ITEM: TIMESTEP", 0) != 0)
      throw FormatError(path + ":" + std::to_string(number) +
                        ": expected 'ITEM: TIMESTEP', found '" + line + "'");
    Frame f;
    const std::string step = next("a time step");
    if (!strict::parse_long(step, f.step))
      throw FormatError(path + ":" + std::to_string(number) + ": bad time step '" + step + "'");
    const std::string count_item = next("'ITEM: NUMBER OF ATOMS' or 'ITEM: NUMBER OF ENTRIES'");
    const bool local = count_item.rfind("ITEM: NUMBER OF ENTRIES", 0) == 0;  // dump local
    if (!local && count_item.rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
      throw FormatError(path + ":" + std::to_string(number) +
                        ": expected 'ITEM: NUMBER OF ATOMS', found '" + count_item + "'");
    const std::string count_text = next("the number of atoms");
    long count = 0;
    if (!strict::parse_long(count_text, count) || count < 0 || count > 1000000000L)
      throw FormatError(path + ":" + std::to_string(number) + ": bad atom count '" + count_text +
                        "' (an integer in [0, 1e9])");
    expect_item("BOX BOUNDS");
    for (int d = 0; d < 3; ++d) {
      std::istringstream b(next("box bounds"));
      std::string lo, hi, extra;
      if (!(b >> lo >> hi) || (b >> extra) || !strict::parse_double(lo, f.box[d][0]) ||
          !strict::parse_double(hi, f.box[d][1]) || !(f.box[d][1] >= f.box[d][0]))
        throw FormatError(path + ":" + std::to_string(number) + ": bad box bounds (two finite numbers, lo <= hi)");
    }
    const std::string item = local ? "ENTRIES" : "ATOMS";
    std::istringstream header(expect_item(item).substr(6 + item.size()));
    for (std::string c; header >> c;) f.columns.push_back(c);
    if (f.columns.empty())
      throw FormatError(path + ":" + std::to_string(number) + ": ATOMS line names no columns");
    for (std::size_t a = 0; a < f.columns.size(); ++a)
      for (std::size_t b = a + 1; b < f.columns.size(); ++b)
        if (f.columns[a] == f.columns[b])
          throw FormatError(path + ":" + std::to_string(number) + ": column '" + f.columns[a] + "' named twice");
    f.source = path + ":" + std::to_string(number);
    f.atoms.reserve(std::min(count, 1000000L));  // a wrong count fails below, not in the allocator
    // the atom lines are split in place (a wave's line record holds about 400,000 of them: a string
    // stream per line was most of wave-velocity's time); a token ends at a blank or the line's end
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; };
    for (long i = 0; i < count; ++i) {
      const std::string &row = next("an atom line");
      std::vector<double> values(f.columns.size());
      std::size_t k = 0;
      for (const char *p = row.data(), *row_end = row.data() + row.size();; ++k) {
        while (p < row_end && blank(*p)) ++p;
        if (p == row_end) break;
        const char *token = p;
        while (p < row_end && !blank(*p)) ++p;
        if (k >= values.size())
          throw FormatError(path + ":" + std::to_string(number) + ": more than the header's " +
                            std::to_string(f.columns.size()) + " values on an atom line");
        if (!strict::parse_double(token, p, values[k]))
          throw FormatError(path + ":" + std::to_string(number) + ": column '" + f.columns[k] + "': '" +
                            strict::printable(std::string(token, p)) + "' is not a finite number below 1e100");
      }
      if (k != values.size())
        throw FormatError(path + ":" + std::to_string(number) + ": atom line with " + std::to_string(k) + " of the header's " +
                          std::to_string(f.columns.size()) + " finite numbers (truncated?)");
      f.atoms.push_back(std::move(values));
    }
    frames.push_back(std::move(f));
  }
  if (frames.empty()) throw FormatError(path + ": no frames");
  return frames;
}

}  // namespace dump

#endif
