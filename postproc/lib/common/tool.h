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

// Parses the command line; returns -1 to go on, or the exit status (0 after --help, 2 on a usage
// error, with the tool's name and CLI11's message naming the option).
inline int parse(CLI::App &app, int argc, char **argv) {
  for (CLI::Option *o : app.get_options()) o->capture_default_str();  // defaults in --help
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success &e) {
    return app.exit(e);
  } catch (const CLI::ParseError &e) {
    std::fprintf(stderr, "%s: %s\n(%s --help for usage)\n", app.get_name().c_str(), e.what(),
                 app.get_name().c_str());
    return 2;
  }
  return -1;
}

inline int run(CLI::App &app, int argc, char **argv, const std::function<int()> &body) {
  if (const int status = parse(app, argc, argv); status >= 0) return status;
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
