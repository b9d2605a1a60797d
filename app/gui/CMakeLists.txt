# colorscan: the workstation's entry point. Only this main() links ui (ARCHITECTURE.md);
# the window and everything in it live in ui/.
include(GNUInstallDirs)

add_executable(colorscan main.cc quit_on_signal.cc quit_on_signal.h)
target_link_libraries(colorscan PRIVATE colorscan_ui colorscan_core)
target_compile_definitions(colorscan PRIVATE COLORSCAN_VERSION="${PROJECT_VERSION}")
colorscan_warnings(colorscan)

install(TARGETS colorscan RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
