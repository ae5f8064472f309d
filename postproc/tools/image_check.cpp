// image-check: is a rendered picture (a ParaView screenshot, a report figure) a coloured view of a
// sample, or blank or one colour? The background is the picture's most frequent colour; a pixel
// belongs to the sample when it differs from the background (sum of |dR|, |dG|, |dB| above 24 of
// 765), and is coloured when its saturation (max - min) / max of R, G, B exceeds 0.3 (the grey of a
// sphere at rest has none; the red or blue of a displaced one about 0.8). Prints the fractions and
// exits 1 when the sample covers less than --min-sample of the picture or its coloured part less than
// --min-coloured of the sample. With --rest (the same view with the sample at rest, whose colours are
// only those of the legend), the coloured part must exceed the rest picture's by --min-coloured.
#include <vtkImageData.h>
#include <vtkObject.h>
#include <vtkPNGReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "common/tool.h"

namespace {

struct Options {
  std::string png, rest;
  double min_sample = 0.01, min_coloured = 0.01;
  int skip_top = 0;  // rows of a legend strip left out
};

struct Fractions {
  double sample = 0, coloured = 0;  // of the picture; of the sample
};

Fractions measure(const std::string &png, int skip_top) {
  if (!std::filesystem::exists(png)) throw std::runtime_error(png + ": no such picture");
  vtkObject::GlobalWarningDisplayOff();
  auto reader = vtkSmartPointer<vtkPNGReader>::New();
  if (!reader->CanReadFile(png.c_str())) throw std::runtime_error(png + ": not a PNG picture");
  reader->SetFileName(png.c_str());
  reader->Update();
  vtkImageData *image = reader->GetOutput();
  int dims[3];
  image->GetDimensions(dims);
  const int channels = image->GetNumberOfScalarComponents();
  if (dims[0] < 2 || dims[1] < 2 || channels < 3 || image->GetScalarType() != VTK_UNSIGNED_CHAR)
    throw std::runtime_error(png + ": not an 8-bit RGB picture of at least 2 x 2 pixels");
  const auto *p = static_cast<const unsigned char *>(image->GetScalarPointer());
  if (skip_top < 0 || skip_top >= dims[1] - 1)
    throw tool::UsageError("--skip-top " + std::to_string(skip_top) + " leaves no rows of " + png);
  // VTK's image rows run bottom to top: the top rows are the last ones
  const long n = static_cast<long>(dims[0]) * (dims[1] - skip_top);
  std::map<long, long> count;
  for (long k = 0; k < n; ++k)
    ++count[(long(p[k * channels]) << 16) | (long(p[k * channels + 1]) << 8) | p[k * channels + 2]];
  const long background =
      std::max_element(count.begin(), count.end(),
                       [](const auto &a, const auto &b) { return a.second < b.second; })
          ->first;
  const int bg[3] = {int(background >> 16), int((background >> 8) & 255), int(background & 255)};
  long sample = 0, coloured = 0;
  for (long k = 0; k < n; ++k) {
    const unsigned char *c = p + k * channels;
    if (std::abs(c[0] - bg[0]) + std::abs(c[1] - bg[1]) + std::abs(c[2] - bg[2]) <= 24) continue;
    ++sample;
    const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
    if (hi > 0 && double(hi - lo) / hi > 0.3) ++coloured;
  }
  const Fractions f{double(sample) / n, sample ? double(coloured) / sample : 0};
  std::printf("image-check: %s: %d x %d, background #%02x%02x%02x, %zu colours; sample %.2f %% of "
              "the picture, coloured %.2f %% of the sample\n",
              png.c_str(), dims[0], dims[1], bg[0], bg[1], bg[2], count.size(), 100 * f.sample,
              100 * f.coloured);
  return f;
}

int run(const Options &o) {
  const Fractions f = measure(o.png, o.skip_top);
  const double base = o.rest.empty() ? 0.0 : measure(o.rest, o.skip_top).coloured;
  if (f.sample < o.min_sample) {
    std::printf("image-check: %s is blank: the sample covers %.3g %% (at least %.3g %% expected)\n",
                o.png.c_str(), 100 * f.sample, 100 * o.min_sample);
    return 1;
  }
  if (f.coloured - base < o.min_coloured) {
    std::printf("image-check: %s shows the sample in one colour: %.3g %% of it coloured%s (at least "
                "%.3g %% more expected)\n",
                o.png.c_str(), 100 * f.coloured,
                o.rest.empty() ? "" : (", " + std::to_string(100 * base) + " % at rest").c_str(),
                100 * o.min_coloured);
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  CLI::App app{
      "image-check: exit 1 unless a PNG shows a sample (pixels off the background) of which a part is "
      "coloured"};
  app.name("image-check");
  Options o;
  app.add_option("--png", o.png, "the picture")->required();
  app.add_option("--min-sample", o.min_sample, "least fraction of the picture off the background");
  app.add_option("--min-coloured", o.min_coloured,
                 "least fraction of the sample that is coloured (beyond the --rest picture's)");
  app.add_option("--rest", o.rest, "the same view with the sample at rest (legend colours only)");
  app.add_option("--skip-top", o.skip_top, "rows at the top left out (a legend strip) [pixels]");
  return tool::run(app, argc, argv, [&] { return run(o); });
}
