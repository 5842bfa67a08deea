# Runs the skinview executable as a user would: commands, output files, bad input.
# info_pose_cli_test compares the model commands' output with the engine's own
# results (the OBJ reader and test models come from tests/model).
skinview_add_test(app_tests
  SOURCES frame_plan_test.cpp cli_test.cpp info_pose_cli_test.cpp shader_cli_test.cpp gltf_cli_test.cpp gpu_skinning_cli_test.cpp compare_cli_test.cpp bytecode_cli_test.cpp x_cli_test.cpp
    render_options_cli_test.cpp viewer_cli_test.cpp xvfb_display.cpp
    external_files_cli_test.cpp diff_cli_test.cpp video_cli_test.cpp json_cli_test.cpp performance_cli_test.cpp
    driver_choice_cli_test.cpp video_output_test.cpp
  LIBS skinview_app_logic engine skinview_test_support fmt::fmt nlohmann_json::nlohmann_json)
add_dependencies(app_tests skinview)
# A driver manifest's library that only marks that the loader opened it
# (fake_vulkan_driver.cpp).
add_library(fake_vulkan_driver MODULE fake_vulkan_driver.cpp)
add_dependencies(app_tests fake_vulkan_driver)
target_compile_definitions(app_tests PRIVATE SKINVIEW_FAKE_VULKAN_DRIVER="$<TARGET_FILE:fake_vulkan_driver>")
