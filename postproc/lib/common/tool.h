// The main() of a tool with CLI11 options: --help from the declarations, a usage error exits 2 with
// CLI11's message, any other error exits 1 with a message naming the tool (never a signal).
#ifndef LIGGGHTS_ROUGH_TOOL_H
#define LIGGGHTS_ROUGH_TOOL_H

#include <cstdio>
#include <exception>
#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace tool {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline int run(CLI::App &app, int argc, char **argv, const std::function<int()> &body) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError &e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  try {
    return body();
  } catch (const UsageError &e) {
    std::fprintf(stderr, "%s: %s (see --help)\n", app.get_name().c_str(), e.what());
    return 2;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "%s: %s\n", app.get_name().c_str(), e.what());
    return 1;
  }
}

}  // namespace tool

#endif
