// PNG figures through gnuplot (Debian gnuplot-nox, pngcairo terminal): a tool writes its data as CSV and
// hands gnuplot a script that reads that CSV, so every figure can be redrawn from its table.
#ifndef LIGGGHTS_ROUGH_PLOT_H
#define LIGGGHTS_ROUGH_PLOT_H

#include <cstdio>
#include <stdexcept>
#include <string>

namespace plot {

// Runs `gnuplot` on `commands` after a PNG terminal header; throws with gnuplot's status on failure.
inline void png(const std::string &png_path, const std::string &commands, int width = 900, int height = 600) {
  const std::string script = png_path + ".gp";
  FILE *f = std::fopen(script.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + script);
  std::fprintf(f, "set terminal pngcairo size %d,%d enhanced font 'sans,11'\nset output '%s'\nset datafile separator ','\n"
                  "set key autotitle columnhead\nset grid\n%s\n",
               width, height, png_path.c_str(), commands.c_str());
  std::fclose(f);
  const std::string command = "gnuplot '" + script + "' 2>&1";
  FILE *p = popen(command.c_str(), "r");
  if (!p) throw std::runtime_error("cannot run gnuplot (install gnuplot-nox: scripts/install-deps.sh)");
  std::string messages;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, p)) messages += buffer;
  const int status = pclose(p);
  if (status != 0) throw std::runtime_error("gnuplot failed on " + script + " (status " + std::to_string(status) + "): " + messages);
  std::remove(script.c_str());
}

}  // namespace plot

#endif
