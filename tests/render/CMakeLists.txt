skinview_add_test(render_tests
  SOURCES first_renderer_golden_test.cpp arm_golden_test.cpp
    texture_test.cpp textured_mesh_test.cpp material_modes_test.cpp gltf_golden_test.cpp gpu_skin_golden_test.cpp
    skinning_check_test.cpp released_textures_test.cpp frames_in_flight_test.cpp
  LIBS engine skinview_test_support)
