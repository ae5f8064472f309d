// PNG figures through gnuplot (Debian gnuplot-nox, pngcairo terminal): a tool writes its data as
// CSV and hands gnuplot a script that reads that CSV, so every figure can be redrawn from its
// table. gnuplot is started directly (posix_spawnp, the script path as its one argument): no shell
// ever sees a file name.
#ifndef LIGGGHTS_ROUGH_PLOT_H
#define LIGGGHTS_ROUGH_PLOT_H

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

extern char **environ;

namespace plot {

// gnuplot's single-quoted string: a quote is doubled, so any path is written literally.
inline std::string quoted(const std::string &text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// The line's displacement maxima in a wave's PREFIX.arrivals.csv (written by wave-velocity: z_mm in
// column 2, t_arrival_ms in 3, on_line in 4) as gnuplot plot items, t across and z up: the maxima of
// the V_S,dL/dt fit as blue dots, and those left out of it (on_line 0, docs/arrival_picking.md) as
// slightly larger orange rings when there are any. marked: the file has the on_line column (a record
// written before that rule does not, and all its maxima are drawn as dots).
inline std::string arrival_maxima(const std::string &arrivals_csv, double point_size, bool marked,
                                  std::size_t left_out) {
  const auto size = [](double ps) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2g", ps);
    return std::string(b);
  };
  std::string items = quoted(arrivals_csv) + (marked ? " using 3:($4 > 0 ? $2 : 1/0)" : " using 3:2") +
                      " with points pt 7 ps " + size(point_size) + " lc rgb 'blue' title 'maxima'";
  if (marked && left_out > 0)
    items += ", " + quoted(arrivals_csv) +
             " using 3:($4 > 0 ? 1/0 : $2) with points pt 6 ps " + size(point_size + 0.2) +
             " lc rgb 'orange' title 'maxima left out (off the line by more than half a period)'";
  return items;
}

// Runs `gnuplot` on `commands` after a PNG terminal header; throws with gnuplot's messages on
// failure.
inline void png(const std::string &png_path, const std::string &commands, int width = 900,
                int height = 600) {
  const std::string script = png_path + ".gp", messages_path = png_path + ".gp.log";
  {
    std::ofstream f(script);
    f << "set terminal pngcairo size " << width << "," << height
      << " enhanced font 'sans,11'\nset output " << quoted(png_path)
      << "\nset datafile separator ','\nset key autotitle columnhead\nset grid\n"
      << commands << "\n";
    if (!f) throw std::runtime_error("cannot write " + script);
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, messages_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  char program[] = "gnuplot";
  char *argv[] = {program, const_cast<char *>(script.c_str()), nullptr};
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw std::runtime_error("cannot run gnuplot (install gnuplot-nox: scripts/install-deps.sh)");
  int status = 0;
  waitpid(pid, &status, 0);
  std::ifstream log(messages_path);
  std::stringstream messages;
  messages << log.rdbuf();
  std::remove(messages_path.c_str());
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("gnuplot failed on " + script + " (status " + std::to_string(status) +
                             "): " + messages.str());
  std::remove(script.c_str());
}

}  // namespace plot

#endif
