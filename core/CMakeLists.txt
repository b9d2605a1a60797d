# core: the engine. Pure C++ on Eigen, OpenCV and small libraries; never Qt, never a device.
find_package(OpenMP REQUIRED COMPONENTS CXX)

colorscan_library(colorscan_core
  calibration/calibration.cc
  calibration/calibration_file.cc
  camera/camera_model.cc
  evaluation/mesh_distance.cc
  frame/organized_frame.cc
  fusion/cloud_fusion.cc
  fusion/mesh_cleanup.cc
  fusion/sparse_tsdf.cc
  image/bayer.cc
  io/atomic_file.cc
  io/json_fields.cc
  io/mesh_file.cc
  io/ply.cc
  laserline/laser_line.cc
  pipeline/frame_pipeline.cc
  registration/cloud_geometry.cc
  registration/features.cc
  registration/frame_registration.cc
  registration/global_alignment.cc
  registration/icp.cc
  registration/kabsch.cc
  registration/point_tree.cc
  registration/pose_graph.cc
  registration/support_removal.cc
  render/point_render.cc
  texture/color_mapping.cc
  triangulation/triangulate.cc)
target_link_libraries(colorscan_core
  PUBLIC Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json nanoflann::nanoflann
          tinyobjloader::tinyobjloader OpenMP::OpenMP_CXX)
