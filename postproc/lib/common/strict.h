// The strict parsing every reader shares: a number is its whole token (no "1.5.5", "20abc", a sign
// inside it or a NUL byte), finite where it enters, and a file whose last line has no newline was cut
// while being written (a killed run, a full disk): it is refused, not read as complete.
#ifndef LIGGGHTS_ROUGH_STRICT_H
#define LIGGGHTS_ROUGH_STRICT_H

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace strict {

// A finite double spelled by the whole token, of magnitude below 1e100: no quantity of this workflow's
// files comes near that in SI units (positions, forces, energies, times), so a larger one is corrupt.
// The token [begin, end), alone or inside a longer line (the dump reader's atom lines: no string per
// token); `end` must be a blank or the line's end, which strtod does not read past.
// std::from_chars (correctly rounded, as strtod, and several times faster) reads what LIGGGHTS
// writes; strtod decides the rest (a leading '+', hexadecimal), so both accept the same tokens.
inline bool parse_double(const char *begin, const char *end, double &v) {
  if (begin == end) return false;
  const auto [stop, error] = std::from_chars(begin, end, v);
  if (error != std::errc() || stop != end) {
    char *strtod_stop = nullptr;
    v = std::strtod(begin, &strtod_stop);
    if (strtod_stop != end) return false;
  }
  return std::fabs(v) < 1e100;
}

inline bool parse_double(const std::string &token, double &v) {
  return parse_double(token.data(), token.data() + token.size(), v);
}

// An integer spelled by the whole token.
inline bool parse_long(const std::string &token, long &v) {
  if (token.empty()) return false;
  char *end = nullptr;
  errno = 0;
  v = std::strtol(token.c_str(), &end, 10);
  return end == token.c_str() + token.size() && errno == 0;
}

// A token as a message can show it: control bytes (a NUL, binary junk) as '?'.
inline std::string printable(const std::string &token) {
  std::string out = token.substr(0, 40);
  for (char &c : out)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return out;
}

// The file ends with a newline (or is empty): otherwise its last line was cut. (A pipe cannot be
// checked this way and is read as it comes.)
inline void require_complete(const std::string &path) {
  if (!std::filesystem::is_regular_file(path)) return;
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) throw std::runtime_error(path + ": cannot open file");
  const std::streamoff size = f.tellg();
  if (size == 0) return;
  f.seekg(size - 1);
  char last = 0;
  f.get(last);
  if (last != '\n')
    throw std::runtime_error(path + ": the last line has no newline: the file was cut while being written (a killed run?)");
}

// Opens a file of a reader whose errors are of type Error: missing and cut files are refused.
template <class Error>
std::ifstream open_complete(const std::string &path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open file");
  try {
    require_complete(path);
  } catch (const std::runtime_error &e) {
    throw Error(e.what());
  }
  return in;
}

}  // namespace strict

#endif
