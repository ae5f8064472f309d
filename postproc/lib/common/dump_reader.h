// Reads LIGGGHTS/LAMMPS text dumps (`dump custom`, `write_dump ... custom`, `dump local`) into
// plain structs: every frame's time step, box and ATOMS columns. A truncated or malformed file is
// an error naming the file and line, never a silently shorter frame.
#ifndef LIGGGHTS_ROUGH_DUMP_READER_H
#define LIGGGHTS_ROUGH_DUMP_READER_H

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dump {

struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Frame {
  long step = 0;
  double box[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  std::vector<std::string> columns;
  std::vector<std::vector<double>> atoms;  // one row per atom (or local entry), in `columns` order

  int column(const std::string &name) const {
    auto it = std::find(columns.begin(), columns.end(), name);
    if (it == columns.end()) throw FormatError("dump has no column '" + name + "'");
    return static_cast<int>(it - columns.begin());
  }
};

inline std::vector<Frame> read(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw FormatError(path + ": cannot open file");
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
    char *end = nullptr;
    const std::string step = next("a time step");
    f.step = std::strtol(step.c_str(), &end, 10);
    if (end == step.c_str())
      throw FormatError(path + ":" + std::to_string(number) + ": bad time step '" + step + "'");
    const std::string count_item = next("'ITEM: NUMBER OF ATOMS' or 'ITEM: NUMBER OF ENTRIES'");
    const bool local = count_item.rfind("ITEM: NUMBER OF ENTRIES", 0) == 0;  // dump local
    if (!local && count_item.rfind("ITEM: NUMBER OF ATOMS", 0) != 0)
      throw FormatError(path + ":" + std::to_string(number) +
                        ": expected 'ITEM: NUMBER OF ATOMS', found '" + count_item + "'");
    const std::string count_text = next("the number of atoms");
    const long count = std::strtol(count_text.c_str(), &end, 10);
    if (end == count_text.c_str() || count < 0)
      throw FormatError(path + ":" + std::to_string(number) + ": bad atom count '" + count_text +
                        "'");
    expect_item("BOX BOUNDS");
    for (int d = 0; d < 3; ++d) {
      std::istringstream b(next("box bounds"));
      if (!(b >> f.box[d][0] >> f.box[d][1]))
        throw FormatError(path + ":" + std::to_string(number) + ": bad box bounds");
    }
    const std::string item = local ? "ENTRIES" : "ATOMS";
    std::istringstream header(expect_item(item).substr(6 + item.size()));
    for (std::string c; header >> c;) f.columns.push_back(c);
    if (f.columns.empty())
      throw FormatError(path + ":" + std::to_string(number) + ": ATOMS line names no columns");
    f.atoms.reserve(count);
    for (long i = 0; i < count; ++i) {
      std::istringstream row(next("an atom line"));
      std::vector<double> values(f.columns.size());
      for (double &v : values)
        if (!(row >> v) || !std::isfinite(v))
          throw FormatError(path + ":" + std::to_string(number) + ": atom line with fewer than " +
                            std::to_string(f.columns.size()) + " finite numbers");
      f.atoms.push_back(std::move(values));
    }
    frames.push_back(std::move(f));
  }
  if (frames.empty()) throw FormatError(path + ": no frames");
  return frames;
}

}  // namespace dump

#endif
