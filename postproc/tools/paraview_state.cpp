// paraview-state: a ParaView state (.pvsm) that shows one wave run as the project's users look at it
// (scripts/paraview.sh opens it): the spheres at their true radius (Point Gaussian, radius array),
// coloured by the displacement along the pulse direction (x for an S-wave, z for a P-wave) on a
// diverging map whose range is symmetric and fitted to the pulse (+- the largest |X(t)| of the
// transmitter), the camera across the sample (z to the right, the polarisation up, parallel
// projection fitted to the sample in a --width x --height view), and the wave time of the run's .pvd
// (seconds) set to the moment the pulse is halfway along (T_pulse / 2 + L / (2 V), V from the run's
// velocity.csv, else the middle of the series). Everything is read from the run: PREFIX.wave.txt,
// PREFIX.pvd and its first snapshot.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/tool.h"
#include "vtk/pvsm.h"
#include "vtk/snapshots.h"
#include "vtk/wave_view.h"
#include "wave/run_files.h"

namespace {

struct Options {
  std::string run, out, displacement = "c_disp[1-3]";
  double time = -1;
  int width = 1600, height = 400;
};

int run(const Options &o) {
  const wave::RunInfo r = wave::read_info(o.run);
  const std::string pvd = o.run + ".pvd", out = o.out.empty() ? o.run + ".pvsm" : o.out;
  const auto series = snapshots::read_pvd(pvd);
  const snapshots::Snapshot first = snapshots::read_vtu(series.front().path, "id", o.displacement);
  if (first.radius.empty())
    throw std::runtime_error(series.front().path + ": no point array 'radius' (the spheres' size)");
  if (o.width < 100 || o.height < 100) throw tool::UsageError("--width and --height must be >= 100");

  const std::size_t shown =  // ParaView snaps to the collection's times
      wave_view::nearest(series, o.time >= 0 ? o.time : wave_view::moment(r, series, 0.5, wave_view::run_velocity(r)));
  const double t = series[shown].t;
  const wave_view::Camera cam = wave_view::across_sample(first, o.width, o.height, 0.65);
  const int component = r.component();
  const double peak = wave_view::pulse_peak(r);

  pvsm::State s;
  const int reader = 100, display = 200, lut = 300, scale_function = 310, bar = 320, view = 400,
            keeper = 500, scene = 510, cue = 520, layout = 600;
  s.add(pvsm::Proxy("sources", "PVDReader", reader, 1, std::filesystem::path(pvd).filename()),
        "sources")
      .text("FileName", std::filesystem::absolute(pvd).string());
  // cool-warm map: blue at -peak, grey at 0, red at +peak; never rescaled by ParaView
  s.add(pvsm::Proxy("lookup_tables", "PVLookupTable", lut, 21, o.displacement + ".PVLookupTable"),
        "lookup_tables")
      .numbers("RGBPoints", {-peak, 0.231, 0.299, 0.754, 0, 0.865, 0.865, 0.865, peak, 0.706,
                             0.016, 0.150})
      .numbers("VectorMode", {1})
      .numbers("VectorComponent", {double(component)})
      .numbers("AutomaticRescaleRangeMode", {-1})
      .text("ColorSpace", "Diverging");
  s.add(pvsm::Proxy("piecewise_functions", "PiecewiseFunction", scale_function, 21, "radius scale"),
        "piecewise_functions");
  s.add(pvsm::Proxy("representations", "ScalarBarWidgetRepresentation", bar, 21,
                    "displacement legend"),
        "scalar_bars")
      .proxies("LookupTable", {lut})
      .text("Title", std::string("displacement u_") + (component == 0 ? "x" : "z") + " [m]")
      .text("ComponentTitle", "")
      .numbers("Visibility", {1})
      .numbers("Orientation", {0})      // horizontal
      .numbers("WindowLocation", {6});  // upper centre
  s.add(pvsm::Proxy("representations", "GeometryRepresentation", display, 21, "wave display"),
        "representations")
      .proxies("Input", {reader}, true)
      .text("Representation", "Point Gaussian")
      .numbers("ShaderPreset", {1})  // Sphere
      .values("ColorArrayName", {"", "", "", "0", o.displacement})
      .proxies("LookupTable", {lut})
      .numbers("ScaleByArray", {1})
      .values("SetScaleArray", {"", "", "", "0", "radius"})
      .numbers("UseScaleFunction", {0})  // the radius array is the sphere's radius
      .numbers("GaussianRadius", {1})
      .proxies("ScaleTransferFunction", {scale_function});
  // camera across the sample: looking along -y, the polarisation x up, z to the right
  s.add(pvsm::Proxy("views", "RenderView", view, 21, "RenderView1"), "views")
      .proxies("Representations", {display, bar})
      .numbers("ViewSize", {double(o.width), double(o.height)})
      .numbers("CameraPosition", {cam.position[0], cam.position[1], cam.position[2]})
      .numbers("CameraFocalPoint", {cam.focal[0], cam.focal[1], cam.focal[2]})
      .numbers("CameraViewUp", {cam.up[0], cam.up[1], cam.up[2]})
      .numbers("CenterOfRotation", {cam.focal[0], cam.focal[1], cam.focal[2]})
      .numbers("CameraParallelProjection", {1})
      .numbers("CameraParallelScale", {cam.scale})
      .numbers("ViewTime", {t});
  s.add(pvsm::Proxy("misc", "TimeKeeper", keeper, 16, "TimeKeeper1"), "timekeeper")
      .numbers("Time", {t})
      .proxies("TimeSources", {reader})
      .proxies("Views", {view});
  s.add(pvsm::Proxy("animation", "AnimationScene", scene, 16, "AnimationScene1"), "animation")
      .numbers("AnimationTime", {t})
      .proxies("Cues", {cue})
      .proxies("TimeKeeper", {keeper})
      .proxies("ViewModules", {view})
      .numbers("PlayMode", {2});  // snap to the snapshots' times
  s.add(pvsm::Proxy("animation", "TimeAnimationCue", cue, 16, "TimeAnimationCue1"), "animation")
      .text("AnimatedPropertyName", "Time")
      .proxies("AnimatedProxy", {keeper})
      .numbers("UseAnimationTime", {1});
  s.add(pvsm::Proxy("misc", "ViewLayout", layout, 20, "Layout #1"), "layouts").layout_of(view);

  // A state of this tool is rewritten; any other file of that name (a state the user saved from
  // ParaView) is kept.
  const std::string mark = "<!-- paraview-state (liggghts-rough):";
  if (std::filesystem::exists(out)) {
    std::ifstream old(out);
    std::string line;
    std::getline(old, line);
    if (line.rfind(mark, 0) != 0)
      throw std::runtime_error(out + " exists and was not written by paraview-state (a state saved "
                               "from ParaView?); move it or choose another --out");
  }
  FILE *f = std::fopen(out.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + out);
  const std::string xml = mark + " the view of wave run " + pvsm::escaped(o.run) +
                          "; rewritten by scripts/paraview.sh -->\n" + s.xml();
  std::fwrite(xml.data(), 1, xml.size(), f);
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + out);
  std::printf("paraview-state: %s: %zu spheres, %zu snapshots, shown at t = %.6g s (snapshot %zu), "
              "u_%s in [-%.3g, %.3g] m\n",
              out.c_str(), first.id.size(), series.size(), t, shown + 1,
              component == 0 ? "x" : "z", peak, peak);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "paraview-state: a ParaView state (.pvsm, no Python) of one wave run: spheres at their radius\n"
      "coloured by the displacement along the pulse, symmetric range fitted to the pulse, camera\n"
      "across the sample, wave time in seconds (scripts/paraview.sh opens it)"};
  app.name("paraview-state");
  Options o;
  app.add_option("--run", o.run, "prefix of the wave run (PREFIX.wave.txt, PREFIX.pvd)")->required();
  app.add_option("--out", o.out, "the state file (default PREFIX.pvsm)");
  app.add_option("--time", o.time, "wave time shown [s] (default: the pulse halfway along)");
  app.add_option("--width", o.width, "view width the camera is fitted to [pixels]");
  app.add_option("--height", o.height, "view height [pixels]");
  app.add_option("--displacement", o.displacement, "the snapshots' displacement array (3 components)");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
