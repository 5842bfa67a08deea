# Installing skinview, embedding its engine, and its .deb (install_test.sh).
# Runs serially: it installs the whole build and builds a consumer program.
add_test(NAME InstallTree.InstallsEmbedsAndPackages
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-output/install)
set_tests_properties(InstallTree.InstallsEmbedsAndPackages PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE
  ENVIRONMENT "SKINVIEW_CACHE_DIR=${CMAKE_BINARY_DIR}/test-output/cache")
