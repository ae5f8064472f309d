// What a LIGGGHTS log says about the cost of its runs: each run's closing line
//   Loop time of T on P procs for S steps with A atoms[, finish time <date>]
// and the split of that loop after it ("Pair  time (%) = t (p)", Neigh, Comm, Outpt, Other).
// Read by key, never by column; a loop line whose numbers do not parse is an error naming the file
// and line (a log cut mid-line, or not LIGGGHTS'). Shared by run-times and bench-figures.
#ifndef LIGGGHTS_ROUGH_LIGGGHTS_LOG_H
#define LIGGGHTS_ROUGH_LIGGGHTS_LOG_H

#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/strict.h"

namespace liggghts_log {

struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// One run's loop line.
struct Loop {
  double seconds = 0, steps = 0, atoms = 0;
  int procs = 0;
  std::string finish;  // the date after "finish time " (empty when the line has none)
  long line = 0;       // where it stood in the log
};

// The number that follows `key` in `line` (the word right after it).
inline double number_after(const std::string &line, const std::string &key, const std::string &where) {
  const std::size_t at = line.find(key);
  if (at == std::string::npos)
    throw FormatError(where + ": no '" + key + "' in '" + strict::printable(line) + "'");
  std::istringstream in(line.substr(at + key.size()));
  std::string token;
  in >> token;
  double v = 0;
  if (!strict::parse_double(token, v))
    throw FormatError(where + ": '" + strict::printable(token) + "' after '" + key + "' is not a number");
  return v;
}

inline bool is_loop_line(const std::string &line) { return line.rfind("Loop time of ", 0) == 0; }

// The loop line as its numbers (where: "FILE:LINE" for the messages).
inline Loop parse_loop(const std::string &line, const std::string &where) {
  Loop l;
  l.seconds = number_after(line, "Loop time of ", where);
  l.procs = static_cast<int>(number_after(line, " on ", where));
  l.steps = number_after(line, " for ", where);
  l.atoms = number_after(line, " with ", where);
  const std::size_t at = line.find("finish time ");
  if (at != std::string::npos) l.finish = line.substr(at + 12);
  return l;
}

// "Pair  time (%) = 1.73 (83.3)" -> key "Pair", 1.73 s, 83.3 %; false for any other line.
inline bool parse_split(const std::string &line, std::string &key, double &seconds, double &percent) {
  for (const char *k : {"Pair", "Neigh", "Comm", "Outpt", "Other"})
    if (line.rfind(k, 0) == 0 && line.find("time (%) =") != std::string::npos) {
      const std::size_t eq = line.find('='), open = line.rfind('(');
      if (open == std::string::npos || open < eq || line.back() != ')') return false;
      std::istringstream in(line.substr(eq + 1, open - eq - 1));
      std::string token;
      in >> token;
      if (!strict::parse_double(token, seconds)) return false;
      if (!strict::parse_double(line.substr(open + 1, line.size() - open - 2), percent)) return false;
      key = k;
      return true;
    }
  return false;
}

// Every loop line of a log, in order. A missing log is an error (a benchmark that did not run).
inline std::vector<Loop> loops_of(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw FormatError(path + ": cannot read the LIGGGHTS log");
  std::vector<Loop> loops;
  long number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (!is_loop_line(line)) continue;
    loops.push_back(parse_loop(line, path + ":" + std::to_string(number)));
    loops.back().line = number;
  }
  return loops;
}

// The loop time of all runs of a log [s].
inline double total_loop_seconds(const std::string &path) {
  double s = 0;
  for (const Loop &l : loops_of(path)) s += l.seconds;
  return s;
}

}  // namespace liggghts_log

#endif
