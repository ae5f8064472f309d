// VTK snapshots of spheres as LIGGGHTS' `dump custom/vtk` writes them (one .vtu per output step, point
// arrays such as id, radius and c_disp[1-3]) and the .pvd collection that orders them in time: read
// with VTK's own XML readers, every defect named with its file (a missing array, a truncated file, a
// collection without data sets). Used by paraview-state (the wave on screen) and by wave-velocity
// --series (V_S from any series).
#ifndef LIGGGHTS_ROUGH_VTK_SNAPSHOTS_H
#define LIGGGHTS_ROUGH_VTK_SNAPSHOTS_H

#include <vtkDataArray.h>
#include <vtkObject.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/strict.h"

namespace snapshots {

struct Entry {
  double t = 0;      // the data set's timestep attribute [s for the project's runs]
  std::string path;  // the .vtu, resolved against the collection's folder
};

// VTK's XML reader trusts the piece sizes of the header (a negative NumberOfPoints crashes it): they
// are checked first, from the file's text header.
inline void check_piece_sizes(const std::string &path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open");
  std::string head(65536, '\0');
  f.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(f.gcount()));
  bool found = false;
  for (const char *key : {"NumberOfPoints=\"", "NumberOfCells=\""}) {
    for (std::size_t at = head.find(key); at != std::string::npos; at = head.find(key, at + 1)) {
      const std::size_t start = at + std::strlen(key), end = head.find('"', start);
      long n = -1;
      if (end == std::string::npos ||
          !strict::parse_long(head.substr(start, end - start), n) || n < 0 || n > 1000000000L)
        throw std::runtime_error(path + ": " + std::string(key, std::strlen(key) - 2) + " '" +
                                 head.substr(start, end == std::string::npos ? 20 : end - start) +
                                 "' is not a count in [0, 1e9]: not a snapshot of a run");
      found = true;
    }
  }
  if (!found)
    throw std::runtime_error(path +
                             ": no NumberOfPoints in its header: not a VTK unstructured grid "
                             "(truncated?)");
}

// The data sets of a .pvd collection in time order; two at one time, a time that is not a number,
// a missing file attribute or an empty collection are errors.
inline std::vector<Entry> read_pvd(const std::string &pvd) {
  namespace fs = std::filesystem;
  if (!fs::exists(pvd)) throw std::runtime_error(pvd + ": no such collection");
  auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
  parser->SetFileName(pvd.c_str());
  vtkObject::GlobalWarningDisplayOff();
  if (!parser->Parse()) throw std::runtime_error(pvd + ": not valid XML (truncated?)");
  vtkXMLDataElement *root = parser->GetRootElement();
  if (!root || std::strcmp(root->GetName(), "VTKFile") != 0 || !root->GetAttribute("type") ||
      std::strcmp(root->GetAttribute("type"), "Collection") != 0)
    throw std::runtime_error(pvd + ": not a VTK collection (<VTKFile type=\"Collection\">)");
  vtkXMLDataElement *collection = root->FindNestedElementWithName("Collection");
  if (!collection) throw std::runtime_error(pvd + ": no <Collection> element");
  const fs::path dir = fs::path(pvd).has_parent_path() ? fs::path(pvd).parent_path() : ".";
  std::vector<Entry> out;
  for (int k = 0; k < collection->GetNumberOfNestedElements(); ++k) {
    vtkXMLDataElement *e = collection->GetNestedElement(k);
    if (std::strcmp(e->GetName(), "DataSet") != 0) continue;
    const char *t = e->GetAttribute("timestep"), *file = e->GetAttribute("file");
    const std::string where = pvd + ": data set " + std::to_string(out.size() + 1);
    double v = 0;
    if (!t || !strict::parse_double(t, v) || !std::isfinite(v))
      throw std::runtime_error(where + ": timestep '" + (t ? t : "") + "' is not a number");
    if (!file || !*file) throw std::runtime_error(where + ": no file attribute");
    const fs::path p(file);
    out.push_back({v, (p.is_absolute() ? p : dir / p).string()});
  }
  if (out.empty()) throw std::runtime_error(pvd + ": the collection holds no data set");
  std::stable_sort(out.begin(), out.end(),
                   [](const Entry &a, const Entry &b) { return a.t < b.t; });
  for (std::size_t k = 1; k < out.size(); ++k)
    if (out[k].t == out[k - 1].t)
      throw std::runtime_error(pvd + ": two data sets at timestep " + std::to_string(out[k].t) +
                               " (" + out[k - 1].path + ", " + out[k].path + ")");
  return out;
}

struct Snapshot {
  std::vector<long> id;
  std::vector<std::array<double, 3>> position;
  std::vector<std::array<double, 3>> vector;  // the requested vector array, if any
  std::vector<double> radius;                 // if the file has one
  double bounds[6] = {0, 0, 0, 0, 0, 0};      // of the sphere centres
  double position_epsilon = 0;  // relative resolution of the stored positions (Float32: 6e-8)
};

// The point array `name` of a grid with `components` components, or an error naming the file and
// the arrays it has.
inline vtkDataArray *point_array(vtkUnstructuredGrid *grid, const std::string &path,
                                 const std::string &name, int components) {
  vtkDataArray *a = grid->GetPointData()->GetArray(name.c_str());
  if (!a) {
    std::string have;
    for (int k = 0; k < grid->GetPointData()->GetNumberOfArrays(); ++k)
      have += (have.empty() ? "" : ", ") +
              std::string(grid->GetPointData()->GetArrayName(k)
                              ? grid->GetPointData()->GetArrayName(k)
                              : "?");
    throw std::runtime_error(path + ": no point array '" + name + "' (it has: " +
                             (have.empty() ? "none" : have) + ")");
  }
  if (a->GetNumberOfComponents() != components)
    throw std::runtime_error(path + ": point array '" + name + "' has " +
                             std::to_string(a->GetNumberOfComponents()) + " components, not " +
                             std::to_string(components));
  return a;
}

// One snapshot: positions, ids (array `id_name`, required), the vector array `vector_name` (empty:
// none) and the radius when present.
inline Snapshot read_vtu(const std::string &path, const std::string &id_name,
                         const std::string &vector_name) {
  check_piece_sizes(path);
  vtkObject::GlobalWarningDisplayOff();
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkUnstructuredGrid *grid = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || !grid || grid->GetNumberOfPoints() == 0 || !grid->GetPoints())
    throw std::runtime_error(path + ": unreadable or empty VTK snapshot (truncated?)");
  const vtkIdType n = grid->GetNumberOfPoints();
  Snapshot s;
  vtkDataArray *ids = point_array(grid, path, id_name, 1);
  vtkDataArray *vec = vector_name.empty() ? nullptr : point_array(grid, path, vector_name, 3);
  vtkDataArray *radius = grid->GetPointData()->GetArray("radius");
  s.id.resize(n);
  s.position.resize(n);
  if (vec) s.vector.resize(n);
  if (radius && radius->GetNumberOfComponents() == 1) s.radius.resize(n);
  for (vtkIdType k = 0; k < n; ++k) {
    const double v = ids->GetComponent(k, 0);
    if (!(v == std::floor(v)))
      throw std::runtime_error(path + ": array '" + id_name + "' holds " + std::to_string(v) +
                               ", not an integer id");
    s.id[k] = static_cast<long>(v);
    grid->GetPoint(k, s.position[k].data());
    if (vec)
      for (int c = 0; c < 3; ++c) s.vector[k][c] = vec->GetComponent(k, c);
    if (!s.radius.empty()) s.radius[k] = radius->GetComponent(k, 0);
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(s.position[k][c]) || (vec && !std::isfinite(s.vector[k][c])))
        throw std::runtime_error(path + ": point " + std::to_string(k) + " is not finite");
  }
  grid->GetBounds(s.bounds);
  s.position_epsilon = grid->GetPoints()->GetDataType() == VTK_FLOAT ? 5.96e-8 : 1.11e-16;
  return s;
}

}  // namespace snapshots

#endif
