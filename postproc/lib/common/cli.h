// Minimal `--name value` command-line parsing for the postprocessors: every value is checked when it
// is read, and a bad or unknown option stops the tool with a message that names it.
#ifndef LIGGGHTS_ROUGH_CLI_H
#define LIGGGHTS_ROUGH_CLI_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace cli {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // `flags` take no value; every other known option takes exactly one.
  Args(int argc, char **argv, const std::set<std::string> &options, const std::set<std::string> &flags = {}) {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "-h" || a == "--help") {
        help_ = true;
        continue;
      }
      if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "' (options start with --)");
      const std::string name = a.substr(2);
      if (flags.count(name)) {
        values_[name] = "1";
      } else if (options.count(name)) {
        if (i + 1 >= argc) throw UsageError("option --" + name + " needs a value");
        values_[name] = argv[++i];
      } else {
        throw UsageError("unknown option --" + name);
      }
    }
  }
  bool help() const { return help_; }
  bool has(const std::string &name) const { return values_.count(name) > 0; }
  std::string text(const std::string &name, const std::string &fallback) const {
    auto it = values_.find(name);
    return it == values_.end() ? fallback : it->second;
  }
  std::string text(const std::string &name) const {
    if (!has(name)) throw UsageError("missing required option --" + name);
    return values_.at(name);
  }
  // A finite number (or "inf" where allowed) within [lo, hi].
  double number(const std::string &name, double fallback, double lo = -HUGE_VAL, double hi = HUGE_VAL, bool allow_inf = false) const {
    if (!has(name)) return fallback;
    return parse(name, values_.at(name), lo, hi, allow_inf);
  }
  double required(const std::string &name, double lo = -HUGE_VAL, double hi = HUGE_VAL, bool allow_inf = false) const {
    return parse(name, text(name), lo, hi, allow_inf);
  }

 private:
  static double parse(const std::string &name, const std::string &s, double lo, double hi, bool allow_inf) {
    char *end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end == s.c_str() || *end != '\0' || std::isnan(v) || (std::isinf(v) && !allow_inf))
      throw UsageError("option --" + name + ": '" + s + "' is not a " + (allow_inf ? "number" : "finite number"));
    if (v < lo || v > hi)
      throw UsageError("option --" + name + ": " + s + " is outside the allowed range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  std::map<std::string, std::string> values_;
  bool help_ = false;
};

// The main() of a postprocessor: parses the options, prints `usage` for --help, runs `body` and turns
// errors into a message naming the tool: exit 2 for a usage error (with the usage), 1 for anything else.
inline int run_tool(int argc, char **argv, const char *name, const char *usage, const std::set<std::string> &options,
                    const std::set<std::string> &flags, const std::function<int(const Args &)> &body) {
  try {
    const Args a(argc, argv, options, flags);
    if (a.help()) {
      std::fputs(usage, stdout);
      return 0;
    }
    return body(a);
  } catch (const UsageError &e) {
    std::fprintf(stderr, "%s: %s\n%s", name, e.what(), usage);
    return 2;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "%s: %s\n", name, e.what());
    return 1;
  }
}

}  // namespace cli

#endif
