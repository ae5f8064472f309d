// compare-dumps: largest difference of chosen columns between the last frames of two text dumps,
// matched by atom id, relative to a scale the caller names (e.g. the displacement amplitude).
#include <cstdio>
#include <map>
#include <string>

#include <cmath>

#include <CLI/CLI.hpp>

#include "common/tool.h"
#include "common/dump_reader.h"

int main(int argc, char **argv) {
  CLI::App app{
      "compare-dumps: the largest absolute difference of the named columns between the last frames "
      "of two\n"
      "dumps, atom by atom (matched on id), divided by --scale. Exit 1 above --tolerance, 2 on bad "
      "input."};
  app.name("compare-dumps");
  std::string file_a, file_b, list;
  double scale = 1.0, tol = HUGE_VAL;
  app.add_option("--a", file_a, "first dump")->required();
  app.add_option("--b", file_b, "second dump")->required();
  app.add_option("--columns", list, "columns to compare, e.g. vx,vy,vz")->required();
  app.add_option("--scale", scale, "divide the differences by this (e.g. the velocity amplitude)")
      ->check(CLI::PositiveNumber);
  app.add_option("--tolerance", tol, "fail above this (default: only report)")
      ->check(CLI::NonNegativeNumber);
  if (const int status = tool::parse(app, argc, argv); status >= 0) return status;
  try {
    const dump::Frame A = dump::read(file_a).back(), B = dump::read(file_b).back();
    if (A.atoms.size() != B.atoms.size())
      throw dump::FormatError("the dumps hold different numbers of atoms");
    std::vector<std::string> names;
    for (std::size_t p = 0; p != std::string::npos;) {
      const std::size_t q = list.find(',', p);
      names.push_back(list.substr(p, q == std::string::npos ? q : q - p));
      p = q == std::string::npos ? q : q + 1;
    }
    std::map<long, const std::vector<double> *> b_by_id;
    const int bid = B.column("id");
    for (const auto &row : B.atoms) b_by_id[static_cast<long>(row[bid])] = &row;
    double worst = 0.0;
    const int aid = A.column("id");
    for (const std::string &n : names) {
      const int ca = A.column(n), cb = B.column(n);
      for (const auto &row : A.atoms) {
        auto it = b_by_id.find(static_cast<long>(row[aid]));
        if (it == b_by_id.end())
          throw dump::FormatError("atom id " + std::to_string(long(row[aid])) +
                                  " is missing from --b");
        worst = std::fmax(worst, std::fabs(row[ca] - (*it->second)[cb]));
      }
    }
    std::printf("max |a - b| / scale over %s = %.6g\n", list.c_str(), worst / scale);
    return worst / scale <= tol ? 0 : 1;
  } catch (const std::exception &e) {
    std::fprintf(stderr, "compare-dumps: %s\n", e.what());
    return 2;
  }
}
