# Interoperability with real peers from Debian's packages (python3-vtk9, python3-open3d):
# see peer_read.py. Debian's /usr/bin/python3 is used, which has those modules.
add_test(NAME test_peers
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/peer_read.py $<TARGET_FILE:colorscan-cli> ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(test_peers PROPERTIES LABELS "interop")
colorscan_test_timeout(120 test_peers)
