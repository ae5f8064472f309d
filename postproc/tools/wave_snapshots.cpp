// wave-snapshots: the wavefront without ParaView, for the report: a few VTK snapshots of a wave run
// rendered with VTK's C++ pipeline into one PNG, one panel per moment, the spheres at their radius
// coloured by the displacement along the pulse (the view of paraview-state: diverging map, range +-
// the pulse's largest |X|, camera across the sample, z to the right). The moments put the pulse's
// peak at 1/(n+1), ..., n/(n+1) of the sample (t = T_pulse/2 + k L / ((n+1) V), V from the run's
// velocity.csv), each snapped to the nearest snapshot. VTK renders through OpenGL on an X display:
// without DISPLAY the tool stops with a message (scripts/wave.sh runs it under xvfb-run).
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkWindowToImageFilter.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "common/tool.h"
#include "vtk/snapshots.h"
#include "vtk/wave_view.h"
#include "wave/run_files.h"

namespace {

template <class T>
using Ptr = vtkSmartPointer<T>;

struct Options {
  std::string run, out, displacement = "c_disp[1-3]";
  int count = 4, width = 1600, panel_height = 220;
};

int run(const Options &o) {
  if (o.count < 1 || o.count > 12) throw tool::UsageError("--count must be in [1, 12]");
  if (o.width < 200 || o.panel_height < 50) throw tool::UsageError("--width >= 200, --panel-height >= 50");
  const char *display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw std::runtime_error("no display (DISPLAY is not set): VTK renders through OpenGL on X; run "
                             "under xvfb-run -a (scripts/wave.sh does)");
  const wave::RunInfo r = wave::read_info(o.run);
  const std::string out = o.out.empty() ? o.run + ".snapshots.png" : o.out;
  const auto series = snapshots::read_pvd(o.run + ".pvd");
  const int component = r.component();
  const double peak = wave_view::pulse_peak(r), V = wave_view::run_velocity(r);

  auto window = Ptr<vtkRenderWindow>::New();
  window->SetOffScreenRendering(1);
  const int legend_height = 70;  // a strip above the panels for the colour legend
  const int height = o.panel_height * o.count + legend_height;
  window->SetSize(o.width, height);
  auto colours = Ptr<vtkColorTransferFunction>::New();
  colours->SetColorSpaceToDiverging();
  colours->AddRGBPoint(-peak, 0.231, 0.299, 0.754);
  colours->AddRGBPoint(0, 0.865, 0.865, 0.865);
  colours->AddRGBPoint(peak, 0.706, 0.016, 0.150);
  // radius 0.5: scaled by 2 x the radius array. The facets set the time of software rendering (a
  // paper-scale panel holds 35,201 spheres of about 10 pixels, where 8 x 6 facets look as round as
  // 12 x 8)
  auto sphere = Ptr<vtkSphereSource>::New();
  sphere->SetThetaResolution(8);
  sphere->SetPhiResolution(6);
  for (int k = 0; k < o.count; ++k) {
    const std::size_t nearest =
        wave_view::nearest(series, wave_view::moment(r, series, (k + 1.0) / (o.count + 1), V));
    const snapshots::Snapshot s = snapshots::read_vtu(series[nearest].path, "id", o.displacement);
    if (s.radius.empty())
      throw std::runtime_error(series[nearest].path + ": no point array 'radius'");
    auto points = Ptr<vtkPoints>::New();
    auto u = Ptr<vtkDoubleArray>::New(), radius = Ptr<vtkDoubleArray>::New();
    u->SetName("u");
    radius->SetName("radius");
    // The camera looks along -y from +y and the spheres are opaque: only those within 2 diameters
    // of the front face can be seen (a 35,201-sphere sample: about a fifth; rendering all of them
    // under Xvfb's software OpenGL took a minute per wave).
    double r_front = 0;
    for (double x : s.radius) r_front = std::fmax(r_front, x);
    const double y_front = s.bounds[3] - 4 * r_front;
    for (std::size_t i = 0; i < s.id.size(); ++i) {
      if (s.position[i][1] < y_front) continue;
      points->InsertNextPoint(s.position[i].data());
      u->InsertNextValue(s.vector[i][component]);
      radius->InsertNextValue(s.radius[i]);
    }
    auto data = Ptr<vtkPolyData>::New();
    data->SetPoints(points);
    data->GetPointData()->AddArray(u);
    data->GetPointData()->AddArray(radius);
    data->GetPointData()->SetActiveScalars("u");
    auto mapper = Ptr<vtkGlyph3DMapper>::New();
    mapper->SetInputData(data);
    mapper->SetSourceConnection(sphere->GetOutputPort());
    mapper->SetScaleArray("radius");
    mapper->SetScaleModeToScaleByMagnitude();
    mapper->SetScaleFactor(2.0);
    mapper->SetLookupTable(colours);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("u");
    mapper->SetScalarRange(-peak, peak);
    mapper->ScalarVisibilityOn();
    auto actor = Ptr<vtkActor>::New();
    actor->SetMapper(mapper);
    auto renderer = Ptr<vtkRenderer>::New();
    renderer->SetBackground(0.32, 0.34, 0.43);
    // panel k from the top, below the legend's strip
    const double top = 1.0 - double(legend_height + k * o.panel_height) / height;
    renderer->SetViewport(0, top - double(o.panel_height) / height, 1, top);
    renderer->AddActor(actor);
    const wave_view::Camera cam = wave_view::across_sample(s, o.width, o.panel_height, 0.8);
    vtkCamera *camera = renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(cam.focal);
    camera->SetPosition(cam.position);
    camera->SetViewUp(cam.up);
    camera->SetParallelScale(cam.scale);
    renderer->ResetCameraClippingRange();
    auto label = Ptr<vtkTextActor>::New();
    char text[128];
    std::snprintf(text, sizeof text, "t = %.4g ms", 1e3 * series[nearest].t);
    label->SetInput(text);
    label->GetTextProperty()->SetFontSize(18);
    label->GetTextProperty()->SetColor(1, 1, 1);
    label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    label->SetPosition(0.01, 0.86);  // above the sample (it fills the lower 80 %)
    renderer->AddViewProp(label);
    window->AddRenderer(renderer);
    std::printf("wave-snapshots: panel %d: t = %.6g s (%s)\n", k + 1, series[nearest].t,
                series[nearest].path.c_str());
  }
  auto legend = Ptr<vtkRenderer>::New();
  legend->SetBackground(0.32, 0.34, 0.43);
  legend->SetViewport(0, 1.0 - double(legend_height) / height, 1, 1);
  auto bar = Ptr<vtkScalarBarActor>::New();
  bar->SetLookupTable(colours);
  bar->SetTitle(component == 0 ? "displacement u_x [m]" : "displacement u_z [m]");
  bar->SetOrientationToHorizontal();
  bar->SetNumberOfLabels(5);
  bar->SetPosition(0.3, 0.02);
  bar->SetWidth(0.4);
  bar->SetHeight(0.96);
  legend->AddViewProp(bar);
  window->AddRenderer(legend);
  window->Render();
  auto grab = Ptr<vtkWindowToImageFilter>::New();
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  auto writer = Ptr<vtkPNGWriter>::New();
  writer->SetFileName(out.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0 || !std::filesystem::exists(out))
    throw std::runtime_error("cannot write " + out);
  std::printf("wave-snapshots: %s (%d panels, u_%s in [-%.3g, %.3g] m)\n", out.c_str(), o.count,
              component == 0 ? "x" : "z", peak, peak);
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "wave-snapshots: a few VTK snapshots of a wave run rendered into one PNG (the wavefront in the\n"
      "report without ParaView); needs an X display (xvfb-run -a)"};
  app.name("wave-snapshots");
  Options o;
  app.add_option("--run", o.run, "prefix of the wave run (PREFIX.wave.txt, PREFIX.pvd)")->required();
  app.add_option("--out", o.out, "the picture (default PREFIX.snapshots.png)");
  app.add_option("--count", o.count, "moments shown (panels)");
  app.add_option("--width", o.width, "picture width [pixels]");
  app.add_option("--panel-height", o.panel_height, "height of each panel [pixels]");
  app.add_option("--displacement", o.displacement, "the snapshots' displacement array (3 components)");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
