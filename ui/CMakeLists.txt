# colorscan_ui: the Qt 6 Widgets layer (main window, panels, the VTK viewport).
#
# Layer rule (ARCHITECTURE.md): ui may link core, hardware and app; nothing below ui links
# Qt or VTK. Qt is PUBLIC here because ui's headers are Qt classes (app/gui includes them); VTK
# is PRIVATE and no ui header includes a VTK header, so VTK stops at this folder.

find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets OpenGL OpenGLWidgets Test Concurrent)

# Explicit, non-Qt components only: without COMPONENTS, Debian's VTK 9.1 also loads its Qt
# module, which is built against Qt 5 and must never enter a Qt 6 process (design note QT6-VTK.md).
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore
  CommonDataModel
  CommonMath
  FiltersCore
  IOGeometry   # vtkSTLReader: opening STL meshes
  InteractionStyle
  RenderingCore
  RenderingOpenGL2
  RenderingUI  # vtkGenericRenderWindowInteractor
)

colorscan_library(colorscan_ui
  main_window.cc
  main_window.h
  main_window_calibration.cc
  main_window_menus.cc
  main_window_merge.cc
  main_window_align.cc
  merge/merge_animation.cc
  merge/merge_animation.h
  merge/live_poses.cc
  merge/live_poses.h
  merge/manual_align_panel.cc
  merge/manual_align_panel.h
  calibration/calibration_charts.cc
  calibration/calibration_charts.h
  calibration/camera_calibration_wizard.cc
  calibration/camera_calibration_wizard.h
  calibration/check_calibration_wizard.cc
  calibration/check_calibration_wizard.h
  calibration/color_calibration_wizard.cc
  calibration/color_calibration_wizard.h
  calibration/color_chart_view.cc
  calibration/color_chart_view.h
  calibration/laser_calibration_wizard.cc
  calibration/laser_calibration_wizard.h
  calibration/save_calibration_page.cc
  calibration/save_calibration_page.h
  io/cloud_edit.cc
  io/cloud_edit.h
  io/model_loader.cc
  io/model_loader.h
  panels/camera_view_panel.cc
  panels/camera_view_panel.h
  panels/merge_panel.cc
  panels/merge_panel.h
  panels/rig_panel.cc
  panels/rig_panel.h
  panels/scan_panel.cc
  panels/scan_panel.h
  panels/view_panel.cc
  panels/view_panel.h
  rig/calibration_session.cc
  rig/calibration_session.h
  rig/check_session.cc
  rig/check_session.h
  rig/color_session.cc
  rig/color_session.h
  rig/device_tap.cc
  rig/device_tap.h
  rig/live_picture.cc
  rig/live_picture.h
  rig/rig_controller.cc
  rig/rig_controller.h
  viewport/click_detector.h
  viewport/lasso_tool.cc
  viewport/lasso_tool.h
  viewport/measure_tool.cc
  viewport/measure_tool.h
  viewport/point_picking.cc
  viewport/point_picking.h
  viewport/scene_overlay.cc
  viewport/scene_overlay.h
  viewport/shading.cc
  viewport/shading.h
  viewport/cloud_view.cc
  viewport/cloud_view.h
  viewport/qt_to_vtk_events.cc
  viewport/qt_to_vtk_events.h
  viewport/vtk_viewport.cc
  viewport/vtk_viewport.h
)
set_target_properties(colorscan_ui PROPERTIES AUTOMOC ON)

target_link_libraries(colorscan_ui
  PUBLIC
    colorscan_app
    colorscan_core
    Qt6::Widgets
    Qt6::OpenGL
    Qt6::OpenGLWidgets
  PRIVATE
    Qt6::Concurrent
    ${VTK_LIBRARIES}
)

# Registers VTK's object factories (the OpenGL2 render window, the interaction styles) for
# the translation units of this target. Without it the viewport stays black and the only
# sign is a warning about vtkInteractionStyle.
vtk_module_autoinit(TARGETS colorscan_ui MODULES ${VTK_LIBRARIES})
