# core: the engine. Pure C++ on Eigen, OpenCV and small libraries; never Qt, never a device.
find_package(OpenMP REQUIRED COMPONENTS CXX)

colorscan_library(colorscan_core
  calibration/calibration.cc
  calibration/calibration_file.cc
  camera/camera_model.cc
  evaluation/mesh_distance.cc
  frame/frame_geometry.cc
  frame/organized_frame.cc
  geometry/model_frame.cc
  image/bayer.cc
  image/line_region.cc
  image/png_codec.cc
  image/bayer_layout.cc
  image/image_file.cc
  io/atomic_file.cc
  io/atomic_writer.cc
  io/json_fields.cc
  io/lzf.cc
  io/mapped_file.cc
  io/mesh_file.cc
  io/model_file.cc
  io/obj_writer.cc
  io/pcd.cc
  io/ply.cc
  laserline/laser_exposure.cc
  io/ply_body.cc
  io/ply_header.cc
  io/ply_write.cc
  io/stl.cc
  io/xyz.cc
  laserline/laser_line.cc
  laserline/laser_line_reference.cc
  laserline/line_rows.cc
  laserline/site_scan.cc
  pipeline/frame_pipeline.cc
  render/point_render.cc
  texture/color_mapping.cc
  triangulation/line_triangulator.cc
  triangulation/triangulate.cc)
target_link_libraries(colorscan_core
  PUBLIC Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json nanoflann::nanoflann
          tinyobjloader::tinyobjloader OpenMP::OpenMP_CXX)
