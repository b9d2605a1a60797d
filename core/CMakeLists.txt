# core: the engine. Pure C++ on Eigen, OpenCV and small libraries; never Qt, never a device.
find_package(OpenMP REQUIRED COMPONENTS CXX)

# The built-in calibration target (the paper's drone), compiled in from its documented JSON.
set(DRONE_TARGET_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/drone_target.inc)
add_custom_command(
  OUTPUT ${DRONE_TARGET_INC}
  COMMAND ${CMAKE_COMMAND} -DIN=${COLORSCAN_RESOURCE_DIR}/targets/drone.json -DOUT=${DRONE_TARGET_INC}
          -P ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
  DEPENDS ${COLORSCAN_RESOURCE_DIR}/targets/drone.json ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
  COMMENT "Embedding resources/targets/drone.json")
set(COLORCHECKER_TARGET_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/colorchecker24_target.inc)
add_custom_command(
  OUTPUT ${COLORCHECKER_TARGET_INC}
  COMMAND ${CMAKE_COMMAND} -DIN=${COLORSCAN_RESOURCE_DIR}/targets/colorchecker24.json -DOUT=${COLORCHECKER_TARGET_INC}
          -P ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
  DEPENDS ${COLORSCAN_RESOURCE_DIR}/targets/colorchecker24.json ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
  COMMENT "Embedding resources/targets/colorchecker24.json")

colorscan_library(colorscan_core
  calibration/calibration.cc
  calibration/calibration_file.cc
  calibration/color_chart.cc
  calibration/color_chart_detection.cc
  calibration/color_correction.cc
  ${COLORCHECKER_TARGET_INC}
  calibration/camera_calibration.cc
  calibration/laser_plane_calibration.cc
  calibration/picture_files.cc
  calibration/pit_detection.cc
  calibration/pit_lattice.cc
  calibration/rotating_plane_fit.cc
  calibration/target_color.cc
  calibration/target_laser_line.cc
  calibration/two_plane_target.cc
  ${DRONE_TARGET_INC}
  camera/camera_model.cc
  evaluation/mesh_distance.cc
  frame/frame_geometry.cc
  frame/organized_frame.cc
  geometry/model_frame.cc
  fusion/cloud_fusion.cc
  fusion/surface_projection.cc
  fusion/mesh_cleanup.cc
  fusion/mesh_topology.cc
  fusion/sparse_tsdf.cc
  image/bayer.cc
  image/line_region.cc
  image/png_codec.cc
  image/bayer_layout.cc
  image/image_file.cc
  io/atomic_file.cc
  io/atomic_writer.cc
  io/file_extension.cc
  io/json_fields.cc
  io/lzf.cc
  io/mapped_file.cc
  io/mesh_file.cc
  io/model_file.cc
  io/obj_writer.cc
  io/pcd.cc
  io/ply.cc
  laserline/laser_albedo.cc
  laserline/laser_exposure.cc
  io/ply_body.cc
  io/ply_header.cc
  io/ply_write.cc
  io/stl.cc
  io/xyz.cc
  laserline/laser_line.cc
  laserline/laser_line_reference.cc
  laserline/line_rows.cc
  laserline/line_smoothing.cc
  laserline/site_scan.cc
  laserline/steger_ridge.cc
  pipeline/frame_pipeline.cc
  registration/cloud_geometry.cc
  registration/features.cc
  registration/color_agreement.cc
  registration/self_depth_noise.cc
  registration/frame_registration.cc
  registration/global_alignment.cc
  registration/icp.cc
  registration/local_quadric.cc
  registration/kabsch.cc
  registration/point_tree.cc
  registration/pose_graph.cc
  registration/support_removal.cc
  render/point_render.cc
  texture/color_mapping.cc
  triangulation/line_triangulator.cc
  triangulation/triangulate.cc)
target_link_libraries(colorscan_core
  PUBLIC Eigen3::Eigen
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json nanoflann::nanoflann
          tinyobjloader::tinyobjloader OpenMP::OpenMP_CXX)
target_include_directories(colorscan_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(colorscan_core PRIVATE opencv_calib3d)  # camera calibration (calibration/)
# The session log (log/, spdlog) and the support bundle's pieces: library versions and the
# .tar.gz writer (io/tar_gz.cc, zlib). docs/reliability.md. Its own library, so spdlog's and
# zlib's flags stay out of the engine's compile lines.
find_package(spdlog REQUIRED)
find_package(ZLIB REQUIRED)
colorscan_library(colorscan_log log/session_log.cc log/library_versions.cc io/tar_gz.cc)
target_link_libraries(colorscan_log PRIVATE spdlog::spdlog ZLIB::ZLIB opencv_core Eigen3::Eigen nlohmann_json::nlohmann_json)
target_link_libraries(colorscan_core PUBLIC colorscan_log)
# The check artifacts of VDI/VDE 2634 part 2 (evaluation/artifact.cc), compiled in from their
# documented JSON, and the check's fits and figures (docs/calibration.md, "Checking").
foreach(ARTIFACT sphere-bar flat-plate)
  string(REPLACE "-" "_" ARTIFACT_ID ${ARTIFACT})
  set(ARTIFACT_INC ${CMAKE_CURRENT_BINARY_DIR}/generated/${ARTIFACT_ID}_artifact.inc)
  add_custom_command(
    OUTPUT ${ARTIFACT_INC}
    COMMAND ${CMAKE_COMMAND} -DIN=${COLORSCAN_RESOURCE_DIR}/artifacts/${ARTIFACT}.json -DOUT=${ARTIFACT_INC}
            -P ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
    DEPENDS ${COLORSCAN_RESOURCE_DIR}/artifacts/${ARTIFACT}.json ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
    COMMENT "Embedding resources/artifacts/${ARTIFACT}.json")
  target_sources(colorscan_core PRIVATE ${ARTIFACT_INC})
endforeach()
target_sources(colorscan_core PRIVATE evaluation/artifact.cc evaluation/shape_fit.cc evaluation/vdi2634.cc)
# Planar calibration boards, their detection and Zhang's method (issue 3, docs/calibration.md);
# the built-in boards compiled in from their documented JSON, like the drone.
set(PLANAR_TARGET_INCS)
foreach(board chessboard charuco circles)
  set(inc ${CMAKE_CURRENT_BINARY_DIR}/generated/${board}_target.inc)
  add_custom_command(
    OUTPUT ${inc}
    COMMAND ${CMAKE_COMMAND} -DIN=${COLORSCAN_RESOURCE_DIR}/targets/${board}.json -DOUT=${inc}
            -P ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
    DEPENDS ${COLORSCAN_RESOURCE_DIR}/targets/${board}.json ${COLORSCAN_SOURCE_ROOT}/cmake/embed_text.cmake
    COMMENT "Embedding resources/targets/${board}.json")
  list(APPEND PLANAR_TARGET_INCS ${inc})
endforeach()
target_sources(colorscan_core PRIVATE
  calibration/camera_refinement.cc
  calibration/charuco_board.cc
  calibration/gray_picture.cc
  calibration/opencv_yaml.cc
  calibration/planar_detection.cc
  calibration/planar_target.cc
  calibration/target_file.cc
  calibration/zhang_calibration.cc
  ${PLANAR_TARGET_INCS})
# cv::aruco (libopencv-contrib-dev) for ChArUco boards, features2d for the circle grid's blobs.
target_link_libraries(colorscan_core PRIVATE opencv_aruco opencv_features2d)
# The turntable's axis: its fit from target views and the calibration file's block (issue 3 item 8),
# and the merge's seeds from its angles (issue 5 item 5).
target_sources(colorscan_core PRIVATE calibration/turntable_axis.cc calibration/turntable_fit.cc
               registration/turntable_seed.cc)
