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

namespace keyvalue {

struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class File {
 public:
  explicit File(const std::string &path) : path_(path) {
    std::ifstream in(path);
    if (!in) throw FormatError(path + ": cannot open file");
    std::string line;
    while (std::getline(in, line)) {
      std::istringstream words(line);
      std::string key;
      if (!(words >> key) || key[0] == '#') continue;
      std::vector<std::string> values;
      for (std::string w; words >> w;) values.push_back(w);
      entries_[key] = values;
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
    char *end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0' || !std::isfinite(v))
      throw FormatError(path_ + ": value of '" + key + "' is not a finite number: '" + t + "'");
    return v;
  }

 private:
  std::string path_;
  std::map<std::string, std::vector<std::string>> entries_;
};

}  // namespace keyvalue

#endif
