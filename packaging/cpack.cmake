# The Debian package (docs/packaging.md): `cpack -G DEB` in a build folder after building.
# Binaries, the desktop file, the icon, the AppStream metadata and the default rig go in;
# the package's library dependencies are worked out by dpkg-shlibdeps from the binaries.
include(GNUInstallDirs)

install(FILES ${CMAKE_SOURCE_DIR}/packaging/colorscan.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${CMAKE_SOURCE_DIR}/resources/icons/colorscan.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/io.github.colorscan.colorscan.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(DIRECTORY ${CMAKE_SOURCE_DIR}/resources/rigs DESTINATION ${CMAKE_INSTALL_DATADIR}/colorscan)

set(CPACK_GENERATOR "DEB")
set(CPACK_PACKAGE_NAME "colorscan")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Color 3D laser scanning workstation")
set(CPACK_PACKAGE_DESCRIPTION "colorscan calibrates a camera and a swept line laser, scans objects in 3D with their colors, merges the frames into one model and exports PLY, OBJ, STL, XYZ and CSV. Runs on a simulated rig without hardware.")
set(CPACK_PACKAGE_CONTACT "colorscan developers <colorscan@example.org>")
set(CPACK_PACKAGING_INSTALL_PREFIX "/usr")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_STRIP_FILES ON)  # the debug info stays in the build folder
# The GUI renders through Mesa when no other OpenGL driver is present.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "libgl1-mesa-dri")
include(CPack)
