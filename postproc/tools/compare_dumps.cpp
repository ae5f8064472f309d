// compare-dumps: largest difference of chosen columns between the last frames of two text dumps,
// matched by atom id, relative to a scale the caller names (e.g. the displacement amplitude).
#include <cstdio>
#include <map>
#include <string>

#include "common/cli.h"
#include "common/dump_reader.h"

static const char *usage = R"(usage: compare-dumps --a FILE --b FILE --columns x,y,z [--scale S] [--tolerance T]
Compares the last frame of two dumps atom by atom (matched on `id`) and prints the largest absolute
difference of the named columns, divided by --scale (default 1). Exit 1 if it exceeds --tolerance
(default: never fails, only reports), 2 on bad input.
)";

int main(int argc, char **argv) {
  try {
    const cli::Args a(argc, argv, {"a", "b", "columns", "scale", "tolerance"});
    if (a.help()) return std::fputs(usage, stdout), 0;
    const double scale = a.number("scale", 1.0, 1e-300);
    const double tol = a.number("tolerance", HUGE_VAL, 0.0, HUGE_VAL, true);
    const dump::Frame A = dump::read(a.text("a")).back(), B = dump::read(a.text("b")).back();
    if (A.atoms.size() != B.atoms.size()) throw dump::FormatError("the dumps hold different numbers of atoms");
    std::vector<std::string> names;
    std::string list = a.text("columns");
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
        if (it == b_by_id.end()) throw dump::FormatError("atom id " + std::to_string(long(row[aid])) + " is missing from --b");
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
