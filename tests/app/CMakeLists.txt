# Runs the skinview executable as a user would: commands, output files, bad input.
skinview_add_test(app_tests
  SOURCES cli_test.cpp
  LIBS engine skinview_test_support)
add_dependencies(app_tests skinview)
