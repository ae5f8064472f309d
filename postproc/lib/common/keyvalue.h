// Reads `key value...` text files written by the decks' print commands (e.g. PREFIX.wave.txt,
// PREFIX.walls.txt of a state): '#' lines are comments, the first word is the key. Missing keys and
// non-numeric values are errors that name the file and the key.
#ifndef LIGGGHTS_ROUGH_KEYVALUE_H
#define LIGGGHTS_ROUGH_KEYVALUE_H

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/strict.h"

namespace keyvalue {

struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class File {
 public:
  explicit File(const std::string &path) : path_(path) {
    std::ifstream in = strict::open_complete<FormatError>(path);
    std::string line;
    for (long number = 1; std::getline(in, line); ++number) {
      std::istringstream words(line);
      std::string key;
      if (!(words >> key) || key[0] == '#') continue;
      std::vector<std::string> values;
      for (std::string w; words >> w;) values.push_back(w);
      // a key written twice is a file of two runs (or a duplicated line): which value is meant?
      if (!entries_.emplace(key, values).second && entries_[key] != values)
        throw FormatError(path + ":" + std::to_string(number) + ": key '" + key + "' given twice with different values");
    }
  }
  bool has(const std::string &key) const { return entries_.count(key) > 0; }
  std::string text(const std::string &key, std::size_t index = 0) const {
    auto it = entries_.find(key);
    if (it == entries_.end() || it->second.size() <= index)
      throw FormatError(path_ + ": no value for '" + key +
                        "' (truncated or not written by the deck?)");
    return it->second[index];
  }
  double number(const std::string &key, std::size_t index = 0) const {
    const std::string t = text(key, index);
    double v = 0;
    if (!strict::parse_double(t, v))
      throw FormatError(path_ + ": value of '" + key + "' is not a finite number below 1e100: '" + strict::printable(t) + "'");
    return v;
  }

 private:
  std::string path_;
  std::map<std::string, std::vector<std::string>> entries_;
};

}  // namespace keyvalue

#endif
