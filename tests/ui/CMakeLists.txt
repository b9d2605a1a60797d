# GUI tests of ui/ (ctest label "gui"). They need an X server with OpenGL: ctest starts a
# virtual one with xvfb-run (Mesa's llvmpipe renders). QT_QPA_PLATFORM=offscreen is no
# substitute: it cannot host a QOpenGLWidget.
find_package(Qt6 6.2 REQUIRED COMPONENTS Widgets OpenGLWidgets Test)
find_program(XVFB_RUN xvfb-run REQUIRED)

add_executable(test_ui
  pixel_census.cc
  pixel_census.h
  test_cloud_view.cc
  test_main.cc
  test_point_picking.cc
  test_viewport.cc
  test_viewport_tools.cc
)
target_link_libraries(test_ui PRIVATE colorscan_ui colorscan_core Qt6::Test GTest::gtest)
colorscan_warnings(test_ui)

# The workstation on the simulated rig (scans, alignment mode, live view): run once, not
# again at device pixel ratio 2 (the scan costs more than the picture checks gain).
add_executable(test_ui_rig
  pixel_census.cc
  pixel_census.h
  test_main.cc
  test_rig_window.cc
  wait_for.h
)
target_link_libraries(test_ui_rig PRIVATE colorscan_ui colorscan_core Qt6::Test GTest::gtest)
colorscan_warnings(test_ui_rig)

# The workflow on the simulated rig: the calibration wizards and the merge view, each its own
# ctest test (one executable, two filters).
add_executable(test_ui_workflow
  pixel_census.cc
  pixel_census.h
  test_calibration_wizards.cc
  test_main.cc
  test_merge_view.cc
  wait_for.h
)
target_link_libraries(test_ui_workflow PRIVATE colorscan_ui colorscan_app colorscan_hardware colorscan_core
                      nlohmann_json::nlohmann_json Qt6::Test GTest::gtest)
colorscan_warnings(test_ui_workflow)

# The screen is big enough for the tests' 800x600 windows at a device pixel ratio of 2: on a
# smaller one the window is squeezed and the scene the tests expect no longer fits in view.
set(colorscan_xvfb ${XVFB_RUN} -a -s "-screen 0 2560x1600x24")
add_test(NAME test_ui COMMAND ${colorscan_xvfb} $<TARGET_FILE:test_ui>)
# The same tests on a "high-DPI" screen (device pixel ratio 2), where a viewport that forgets
# the ratio draws into a quarter of the widget.
add_test(NAME test_ui.dpr2 COMMAND ${colorscan_xvfb} $<TARGET_FILE:test_ui>)
set_tests_properties(test_ui.dpr2 PROPERTIES ENVIRONMENT "QT_SCALE_FACTOR=2")
# xvfb-run -a picks a free display number, but two starting at the same moment can pick the
# same one: tests that start an X server share the "xvfb" lock (ctest -j runs them in turn).
add_test(NAME test_ui_rig COMMAND ${colorscan_xvfb} $<TARGET_FILE:test_ui_rig>)
add_test(NAME test_ui_calibration COMMAND ${colorscan_xvfb} $<TARGET_FILE:test_ui_workflow> --gtest_filter=CalibrationWizardTest.*)
add_test(NAME test_ui_merge COMMAND ${colorscan_xvfb} $<TARGET_FILE:test_ui_workflow> --gtest_filter=MergeViewTest.*)
set_tests_properties(test_ui test_ui.dpr2 test_ui_rig PROPERTIES LABELS gui RESOURCE_LOCK xvfb)
colorscan_test_timeout(300 test_ui test_ui.dpr2 test_ui_rig)

# colorscan as its own process: SIGTERM and SIGINT in the alignment mode turn the laser off
# and quit (docs/reliability.md). Plain GoogleTest: the GUI under test is the child process.
add_executable(test_gui_signals test_gui_signals.cc)
target_link_libraries(test_gui_signals PRIVATE GTest::gtest GTest::gtest_main)
target_compile_definitions(test_gui_signals PRIVATE COLORSCAN_GUI="$<TARGET_FILE:colorscan>")
add_dependencies(test_gui_signals colorscan)
colorscan_warnings(test_gui_signals)
add_test(NAME test_gui_signals COMMAND ${colorscan_xvfb} $<TARGET_FILE:test_gui_signals>)
set_tests_properties(test_gui_signals PROPERTIES LABELS gui RESOURCE_LOCK xvfb)
colorscan_test_timeout(600 test_gui_signals)
set_tests_properties(test_ui_calibration test_ui_merge PROPERTIES LABELS gui RESOURCE_LOCK xvfb)
colorscan_test_timeout(900 test_ui_calibration test_ui_merge)

# The calibration check wizard on the simulated rig (its own executable and ctest test).
add_executable(test_ui_check pixel_census.cc pixel_census.h test_check_wizard.cc test_main.cc wait_for.h)
target_link_libraries(test_ui_check PRIVATE colorscan_ui colorscan_app colorscan_core Qt6::Test GTest::gtest)
colorscan_warnings(test_ui_check)
add_test(NAME test_ui_check COMMAND ${colorscan_xvfb} $<TARGET_FILE:test_ui_check>)
set_tests_properties(test_ui_check PROPERTIES LABELS gui RESOURCE_LOCK xvfb)
colorscan_test_timeout(600 test_ui_check)

# The color chart wizard on the simulated rig (its own executable and ctest test).
add_executable(test_ui_color pixel_census.cc pixel_census.h sim_window_fixture.h test_color_wizard.cc test_main.cc wait_for.h)
target_link_libraries(test_ui_color PRIVATE colorscan_ui colorscan_app colorscan_hardware colorscan_core Qt6::Test GTest::gtest)
colorscan_warnings(test_ui_color)
add_test(NAME test_ui_color COMMAND ${colorscan_xvfb} $<TARGET_FILE:test_ui_color>)
set_tests_properties(test_ui_color PROPERTIES LABELS gui RESOURCE_LOCK xvfb)
colorscan_test_timeout(600 test_ui_color)
