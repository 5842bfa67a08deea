# The layers' include direction, checked twice:
#  - check_layers.sh greps every #include of the tree (Vulkan below the engine,
#    test code in the product, relative includes: what a compiler cannot see);
#  - check_probes.sh compiles probes: each includes one header against one
#    library's include directories alone (cmake/skinview_headers.cmake), and
#    must fail ("no") or compile ("yes"). A lower layer reaching a higher one,
#    or anyone reaching vs11's internals, must fail to compile; the controls
#    show that the same probe compiles where the header is the library's own.
add_test(NAME Layering.IncludesPointDownTheLayers COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR})

set(probes)
# skinview_layer_probe(NAME LIBRARY HEADER yes|no)
function(skinview_layer_probe name library header expect)
  set(target layering_probe_${name})
  add_library(${target} OBJECT EXCLUDE_FROM_ALL probe.cpp)
  target_link_libraries(${target} PRIVATE ${library})
  target_compile_definitions(${target} PRIVATE SKINVIEW_PROBE_HEADER="${header}")
  set(probes ${probes} "${target}:${expect}:${header}" PARENT_SCOPE)
endfunction()
# Each library may include its own headers (and those of what it links)...
skinview_layer_probe(vs11_own vs11 vs11/program.hpp yes)
skinview_layer_probe(vs11_internals vs11_internals vs11/lexer.hpp yes)
skinview_layer_probe(core_own engine_core engine/anim/pose.hpp yes)
skinview_layer_probe(core_vsskin engine_core engine/vsskin/skinning_shader.hpp yes)
skinview_layer_probe(core_view engine_core engine/view/camera.hpp yes)
skinview_layer_probe(core_vs11 engine_core vs11/assemble.hpp yes)
skinview_layer_probe(engine_own engine engine/gpu/device.hpp yes)
skinview_layer_probe(engine_core_below engine engine/anim/pose.hpp yes)
# ...and nothing of a higher layer, of vs11's internals, of the app or the tests.
skinview_layer_probe(vs11_anim vs11 engine/anim/pose.hpp no)
skinview_layer_probe(vs11_lexer vs11 vs11/lexer.hpp no)
skinview_layer_probe(core_gpu engine_core engine/gpu/device.hpp no)
skinview_layer_probe(core_render engine_core engine/render/scene_renderer.hpp no)
skinview_layer_probe(core_lexer engine_core vs11/lexer.hpp no)
skinview_layer_probe(engine_app engine app/frame_plan.hpp no)
skinview_layer_probe(engine_tests engine tests/support/golden.hpp no)
skinview_layer_probe(engine_parser engine vs11/parser.hpp no)
add_test(NAME Layering.LowerLayersCannotIncludeHigherOnes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_probes.sh ${CMAKE_COMMAND} ${CMAKE_BINARY_DIR} ${probes})
set_tests_properties(Layering.LowerLayersCannotIncludeHigherOnes PROPERTIES TIMEOUT 600)
