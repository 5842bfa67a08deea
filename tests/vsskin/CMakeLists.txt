# Driving vs_1_1 skinning shaders (engine/vsskin, in engine_core): interface
# annotations, batching, constants and vertex streams, checked through the
# vs11 interpreter against the C++ reference skinner. No Vulkan here, so the
# fuzzing tree runs it too. bounded_read_test drives vs11's preprocessor, an
# internal header (vs11_internals).
skinview_add_test(vsskin_tests
  SOURCES shader_interface_test.cpp batching_test.cpp interpreter_skinning_test.cpp spirv_cache_test.cpp
    bounded_read_test.cpp output_check_test.cpp
  LIBS engine_core vs11_internals)
