#include "ui/io/model_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkPoints.h>

#include "app/project/project.h"
#include "core/common/errors.h"
#include "core/io/mesh_file.h"
#include "core/io/ply.h"
#include "core/io/file_extension.h"

namespace colorscan::ui {
namespace {

namespace fs = std::filesystem;

// VTK's STL reader (binary and ASCII) merges the triangles' corners into shared vertices.
core::PointCloud ReadStl(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) throw core::InputError(path + ": no such file");
  vtkNew<vtkSTLReader> reader;
  reader->SetFileName(path.c_str());
  reader->MergingOn();
  reader->Update();
  vtkPolyData* poly = reader->GetOutput();
  if (reader->GetErrorCode() != 0 || poly == nullptr || poly->GetNumberOfPoints() == 0 ||
      poly->GetNumberOfPolys() == 0) {
    throw core::InputError(path + ": not a readable STL file (no triangles found)");
  }
  core::PointCloud cloud;
  cloud.positions_mm.reserve(static_cast<std::size_t>(poly->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < poly->GetNumberOfPoints(); ++i) {
    const double* p = poly->GetPoint(i);
    cloud.positions_mm.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]),
                                    static_cast<float>(p[2]));
  }
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = poly->GetPolys();
  polys->InitTraversal();
  while (polys->GetNextCell(ids)) {
    if (ids->GetNumberOfIds() != 3) continue;
    cloud.faces.push_back({static_cast<std::int32_t>(ids->GetId(0)),
                           static_cast<std::int32_t>(ids->GetId(1)),
                           static_cast<std::int32_t>(ids->GetId(2))});
  }
  return cloud;
}

void Append(const core::PointCloud& part, core::PointCloud& whole) {
  // Attributes survive only when every part has them (else they would not be one per point).
  const bool first = whole.empty();
  auto join = [](auto& into, const auto& from, bool keep) {
    if (keep) {
      into.insert(into.end(), from.begin(), from.end());
    } else {
      into.clear();
    }
  };
  const bool colors = part.has_colors() && (first || whole.has_colors());
  const bool normals = part.has_normals() && (first || whole.has_normals());
  const bool curvature = part.has_curvature() && (first || whole.has_curvature());
  whole.positions_mm.insert(whole.positions_mm.end(), part.positions_mm.begin(), part.positions_mm.end());
  join(whole.colors, part.colors, colors);
  join(whole.normals, part.normals, normals);
  join(whole.curvature, part.curvature, curvature);
}

LoadedModel LoadProject(const std::string& dir, const std::vector<int>& wanted) {
  const app::ProjectManifest manifest = app::ReadManifest(dir);
  LoadedModel model;
  model.project_dir = dir;
  model.name = fs::path(dir).filename().string();
  if (model.name.empty()) model.name = fs::path(dir).parent_path().filename().string();
  const int count = static_cast<int>(manifest.frames.size());
  std::vector<int> frames = wanted;
  if (frames.empty()) {
    for (int i = 0; i < count; ++i) frames.push_back(i);
  }
  for (const int i : frames) {
    if (i < 0 || i >= count) {
      throw core::InputError(dir + "/project.json: it has no frame " + std::to_string(i));
    }
    const std::string& file = manifest.frames[static_cast<std::size_t>(i)].file;
    const core::PointCloud part = core::ReadPly((fs::path(dir) / file).string());
    Append(part, model.cloud);
    model.frame_of_point.insert(model.frame_of_point.end(), part.size(), static_cast<std::uint16_t>(i));
    model.frame_files.push_back(file);
  }
  return model;
}

}  // namespace

core::PointCloud MeshToCloud(const core::TriangleMesh& mesh) {
  core::PointCloud cloud;
  cloud.positions_mm = mesh.vertices_mm;
  cloud.colors = mesh.colors;
  cloud.faces = mesh.faces;
  return cloud;
}

LoadedModel LoadModel(const std::string& path, const std::vector<int>& frames) {
  std::error_code error;
  if (fs::is_directory(path, error)) return LoadProject(path, frames);
  const std::string ext = core::LowerCaseExtension(path);
  LoadedModel model;
  model.name = fs::path(path).filename().string();
  if (ext == ".ply") {
    model.cloud = core::ReadPly(path);
  } else if (ext == ".obj") {
    model.cloud = MeshToCloud(core::ReadMesh(path));
  } else if (ext == ".stl") {
    model.cloud = ReadStl(path);
  } else {
    throw core::InputError(path + ": unknown kind of file (expected .ply, .obj, .stl or a project folder)");
  }
  return model;
}

}  // namespace colorscan::ui
