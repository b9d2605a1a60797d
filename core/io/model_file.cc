#include "core/io/model_file.h"

#include <filesystem>

#include "core/common/errors.h"
#include "core/io/mesh_file.h"
#include "core/io/obj_writer.h"
#include "core/io/pcd.h"
#include "core/io/ply.h"
#include "core/io/stl.h"
#include "core/io/xyz.h"
#include "core/io/file_extension.h"

namespace colorscan::core {
namespace {

PointCloud FromMesh(TriangleMesh mesh) {
  PointCloud cloud;
  cloud.positions_mm = std::move(mesh.vertices_mm);
  cloud.colors = std::move(mesh.colors);
  cloud.faces = std::move(mesh.faces);
  return cloud;
}

TriangleMesh ToMesh(const PointCloud& cloud) {
  TriangleMesh mesh;
  mesh.vertices_mm = cloud.positions_mm;
  mesh.colors = cloud.colors;
  mesh.faces = cloud.faces;
  return mesh;
}

}  // namespace

std::optional<ModelFormat> ModelFormatNamed(const std::string& name) {
  if (name == "ply") return ModelFormat::kPly;
  if (name == "ply-ascii") return ModelFormat::kPlyAscii;
  if (name == "obj") return ModelFormat::kObj;
  if (name == "stl") return ModelFormat::kStl;
  if (name == "stl-ascii") return ModelFormat::kStlAscii;
  if (name == "xyz") return ModelFormat::kXyz;
  if (name == "csv") return ModelFormat::kCsv;
  if (name == "pcd") return ModelFormat::kPcd;
  return std::nullopt;
}

std::string ModelFormatName(ModelFormat format) {
  switch (format) {
    case ModelFormat::kPly: return "ply";
    case ModelFormat::kPlyAscii: return "ply-ascii";
    case ModelFormat::kObj: return "obj";
    case ModelFormat::kStl: return "stl";
    case ModelFormat::kStlAscii: return "stl-ascii";
    case ModelFormat::kXyz: return "xyz";
    case ModelFormat::kCsv: return "csv";
    case ModelFormat::kPcd: return "pcd";
  }
  return "?";
}

std::optional<ModelFormat> ModelFormatForPath(const std::string& path) {
  const std::string ext = LowerCaseExtension(path);
  if (ext == ".ply") return ModelFormat::kPly;
  if (ext == ".obj") return ModelFormat::kObj;
  if (ext == ".stl") return ModelFormat::kStl;
  if (ext == ".xyz" || ext == ".txt" || ext == ".asc") return ModelFormat::kXyz;
  if (ext == ".csv") return ModelFormat::kCsv;
  if (ext == ".pcd") return ModelFormat::kPcd;
  return std::nullopt;
}

bool CanWrite(ModelFormat format) { return format != ModelFormat::kPcd; }

PointCloud ReadModel(const std::string& path) {
  const auto format = ModelFormatForPath(path);
  if (!format)
    throw InputError(path + ": unknown model format '" + LowerCaseExtension(path) +
                     "' (expected .ply, .obj, .stl, .xyz, .csv or .pcd)");
  switch (*format) {
    case ModelFormat::kPly: case ModelFormat::kPlyAscii: return ReadPly(path);
    case ModelFormat::kObj: return FromMesh(ReadObj(path));
    case ModelFormat::kStl: case ModelFormat::kStlAscii: return FromMesh(ReadStl(path));
    case ModelFormat::kXyz: case ModelFormat::kCsv: return ReadXyz(path);
    case ModelFormat::kPcd: return ReadPcd(path);
  }
  return {};
}

void WriteModel(const std::string& path, const PointCloud& cloud, ModelFormat format) {
  switch (format) {
    case ModelFormat::kPly: return WritePly(path, cloud, PlyEncoding::kBinaryLittleEndian);
    case ModelFormat::kPlyAscii: return WritePly(path, cloud, PlyEncoding::kAscii);
    case ModelFormat::kObj: return WriteObj(path, cloud);
    case ModelFormat::kStl: case ModelFormat::kStlAscii:
      if (!cloud.has_faces()) throw InputError(path + ": STL holds triangles only, and this model is a point cloud without faces");
      return WriteStl(path, ToMesh(cloud), format == ModelFormat::kStl ? StlEncoding::kBinary : StlEncoding::kAscii);
    case ModelFormat::kXyz: return WriteXyz(path, cloud, XyzStyle::kSpaces);
    case ModelFormat::kCsv: return WriteXyz(path, cloud, XyzStyle::kCsv);
    case ModelFormat::kPcd: throw InputError(path + ": colorscan reads PCD files but does not write them");
  }
}

}  // namespace colorscan::core
