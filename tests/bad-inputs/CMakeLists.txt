# The bad-input catalogue (README.md): cases.json run through the skinview
# executable, one test per case.
skinview_add_test(bad_inputs_tests
  SOURCES bad_inputs_test.cpp catalogue.cpp
  LIBS skinview_test_support nlohmann_json::nlohmann_json)
add_dependencies(bad_inputs_tests skinview)
# The tests are discovered from the manifest after linking: a changed manifest
# relinks, so that ctest knows its cases.
set_property(TARGET bad_inputs_tests APPEND PROPERTY LINK_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cases.json")
