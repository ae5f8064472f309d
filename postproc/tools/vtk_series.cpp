// vtk-series: the ParaView index of a wave run's snapshots. Reads every PREFIX_<step>.vtu that
// decks/wave.liggghts wrote (dump custom/vtk) with VTK's XML reader, checks that each holds the
// spheres and the displacement, and writes PREFIX.pvd with the physical wave time t = (step -
// step0) dt of each file, so that ParaView's time slider shows seconds. A truncated or unreadable
// snapshot is an error.
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "common/tool.h"
#include "vtk/snapshots.h"
#include "wave/run_files.h"

namespace {

struct Options {
  std::string run, out;
};

int run(const Options &o) {
  namespace fs = std::filesystem;
  const std::string prefix = o.run, out = o.out.empty() ? o.run + ".pvd" : o.out;
  const wave::RunInfo r = wave::read_info(prefix);
  vtkObject::GlobalWarningDisplayOff();  // a bad file is reported below, by name, instead of VTK's
                                         // trace
  const fs::path base(prefix);
  const fs::path dir = base.has_parent_path() ? base.parent_path() : fs::path(".");
  const std::string stem = base.filename().string() + "_";
  std::vector<std::pair<long, std::string>> files;
  for (const auto &entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(stem, 0) != 0 || entry.path().extension() != ".vtu") continue;
    const std::string number = name.substr(stem.size(), name.size() - stem.size() - 4);
    if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) continue;
    files.push_back({std::stol(number), name});
  }
  if (files.empty())
    throw std::runtime_error("no snapshots " + prefix +
                             "_<step>.vtu (was the run made with vtk_dt = 0?)");
  std::sort(files.begin(), files.end());
  // Snapshots of this run only: a file whose time lies outside [0, t_end] was left by another run.
  for (const auto &f : files) {
    const double t = (f.first - r.step0) * r.dt;
    if (t < -0.5 * r.dt || t > r.t_run + 0.5 * r.dt)
      throw std::runtime_error(
          (dir / f.second).string() + ": snapshot at t = " + std::to_string(t) +
          " s, outside this run's [0, " + std::to_string(r.t_run) + "] s (" + prefix +
          ".wave.txt): left by another run; remove it or rerun with --replace");
  }
  long points = -1;
  for (const auto &f : files) {
    auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
    const std::string path = (dir / f.second).string();
    snapshots::check_piece_sizes(path);
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkUnstructuredGrid *grid = reader->GetOutput();
    if (reader->GetErrorCode() != 0 || !grid || grid->GetNumberOfPoints() == 0)
      throw std::runtime_error(path + ": unreadable or empty VTK snapshot (truncated?)");
    if (points >= 0 && grid->GetNumberOfPoints() != points)
      throw std::runtime_error(path + ": " + std::to_string(grid->GetNumberOfPoints()) +
                               " spheres, the first snapshot " + std::to_string(points));
    points = grid->GetNumberOfPoints();
    bool displacement = false;  // LIGGGHTS names the vector c_disp[1-3]
    for (int k = 0; k < grid->GetPointData()->GetNumberOfArrays(); ++k) {
      const char *name = grid->GetPointData()->GetArrayName(k);
      displacement = displacement || (name && std::string(name).rfind("c_disp", 0) == 0);
    }
    if (!displacement) throw std::runtime_error(path + ": no displacement array (c_disp)");
  }
  FILE *p = std::fopen(out.c_str(), "w");
  if (!p) throw std::runtime_error("cannot write " + out);
  std::fprintf(
      p,
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n");
  for (const auto &f : files)
    std::fprintf(p, "    <DataSet timestep=\"%.9g\" part=\"0\" file=\"%s\"/>\n",
                 (f.first - r.step0) * r.dt, f.second.c_str());
  std::fprintf(p, "  </Collection>\n</VTKFile>\n");
  std::fclose(p);
  std::printf("vtk-series: %zu snapshots of %ld spheres, t = %.4g .. %.4g s: %s\n", files.size(),
              points, (files.front().first - r.step0) * r.dt, (files.back().first - r.step0) * r.dt,
              out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "vtk-series: indexes PREFIX_<step>.vtu (all spheres, written by decks/wave.liggghts) as "
      "FILE.pvd with\n"
      "the wave time of each snapshot; fails on a missing, truncated or unreadable snapshot, or "
      "one of another run"};
  app.name("vtk-series");
  Options o;
  app.add_option("--run", o.run, "prefix of the wave run")->required();
  app.add_option("--out", o.out, "the .pvd index (default PREFIX.pvd)");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
