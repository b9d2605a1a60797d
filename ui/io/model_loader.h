#pragma once
// Reading what the workstation can open: a PLY point cloud or mesh, an OBJ or STL mesh, or a
// project folder (docs CLI.md, "Project") whose frames are shown together, each point
// knowing its frame (for per-frame shading and switching frames on and off).
// No GUI: the main window runs it off the GUI thread.

#include <cstdint>
#include <string>
#include <vector>

#include "core/geometry/point_cloud.h"

namespace colorscan::ui {

struct LoadedModel {
  core::PointCloud cloud;
  std::vector<std::uint16_t> frame_of_point;  // projects only, else empty
  std::string project_dir;                    // projects only
  std::vector<std::string> frame_files;       // projects only: the frames read, in order
  std::string name;                           // what the title bar calls it
};

// A project folder, or a .ply, .obj or .stl file. `frames`: for a project, the indexes into
// its frame list to read (empty: all). Throws core::InputError naming the file and the problem.
LoadedModel LoadModel(const std::string& path, const std::vector<int>& frames = {});

// An OBJ or STL mesh as a cloud with faces (vertex colors when the file has them).
core::PointCloud MeshToCloud(const core::TriangleMesh& mesh);

}  // namespace colorscan::ui
