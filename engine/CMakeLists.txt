# The engine, in two static libraries, one per layer (docs/architecture.md).
# Both depend on vs11 only among our libraries. Includes are spelled from the
# repository root ("engine/gpu/device.hpp") so that they never collide with
# system headers, but the root is no one's include path: each library exposes
# its own folders alone (skinview_header_tree, cmake/skinview_headers.cmake),
# so engine_core cannot include the Vulkan engine, and neither can include app/.
#
# engine_core: everything that needs no Vulkan (images, animation, skinning,
# scenes, model import and export, file utilities, driving vs_1_1 skinning
# shaders, the camera and the overlays' geometry). The fuzz targets and the
# sanitizer build of the CPU tests link this alone.
add_library(engine_core STATIC
  image/png_io.cpp
  image/png_encode.cpp
  image/yuv420.cpp
  image/picture_queue.cpp
  image/png_write_queue.cpp
  image/mip_chain.cpp
  image/image_compare.cpp
  image/text_label.cpp
  image/contact_sheet.cpp
  image/edge_mask.cpp
  anim/transform.cpp
  anim/skeleton.cpp
  anim/pose.cpp
  anim/animation.cpp
  skin/skinning.cpp
  skin/skinning_sse2.cpp
  skin/skinning_avx2.cpp
  skin/skinning_avx512.cpp
  scene/mesh.cpp
  scene/skinned_model.cpp
  scene/morph.cpp
  scene/skinned_runtime.cpp
  scene/arm.cpp
  scene/chain_rig.cpp
  scene/weight_heat_map.cpp
  model/native_format.cpp
  model/model_loader.cpp
  model/gltf/gltf_loader.cpp
  model/gltf/gltf_accessor.cpp
  model/gltf/gltf_skeleton.cpp
  model/gltf/gltf_material.cpp
  model/gltf/gltf_mesh.cpp
  model/gltf/gltf_morph.cpp
  model/gltf/gltf_animation.cpp
  model/gltf/gltf_json_scan.cpp
  model/gltf/gltf_uri.cpp
  model/gltf/gltf_compressed_json.cpp
  model/gltf/gltf_meshopt.cpp
  model/gltf/gltf_draco.cpp
  model/x/x_document.cpp
  model/x/x_model.cpp
  model/x/x_texture.cpp
  model/obj_writer.cpp
  util/text_file.cpp
  util/atomic_file.cpp
  util/cache_dir.cpp
  util/cache_file.cpp
  util/sha256.cpp
  util/worker_pool.cpp
  util/stage_times.cpp
  util/freed_memory.cpp
  vsskin/shader_interface.cpp
  vsskin/batching.cpp
  vsskin/constant_file.cpp
  vsskin/vertex_stream.cpp
  vsskin/skinning_shader.cpp
  vsskin/spirv_cache.cpp
  vsskin/output_check.cpp
  view/camera.cpp
  view/overlay_geometry.cpp
  ${SKINVIEW_BUILTIN_SHADERS_CPP}   # shaders/skin/*.vsh as text (vsskin/builtin_shaders.hpp)
)
add_dependencies(engine_core skinview_builtin_shaders)
skinview_header_tree(engine_core DIRECTORIES
  engine/anim engine/skin engine/scene engine/model engine/image engine/util engine/vsskin engine/view)
target_compile_definitions(engine_core PUBLIC
  GLM_FORCE_DEPTH_ZERO_TO_ONE      # Vulkan and D3D clip space: z in [0, w]
  GLM_FORCE_RADIANS
  SKINVIEW_VERSION="${PROJECT_VERSION}")
target_link_libraries(engine_core
  PUBLIC vs11 glm::glm
  PRIVATE $<BUILD_INTERFACE:skinview_warnings> TinyGLTF::TinyGLTF ${SKINVIEW_STB_LIBRARY} PNG::PNG ZLIB::ZLIB ${SKINVIEW_DEFLATE_LIBRARY} fmt::fmt
          nlohmann_json::nlohmann_json meshoptimizer::meshoptimizer draco::draco Threads::Threads)

# engine: Vulkan rendering and GPU skinning on top of engine_core. The
# fuzzing tree (SKINVIEW_FUZZ) has no Vulkan parts and leaves it out.
if(SKINVIEW_FUZZ)
  return()
endif()
add_library(engine STATIC
  gpu/loader.cpp
  gpu/check.cpp
  gpu/instance.cpp
  gpu/device_select.cpp
  gpu/device.cpp
  gpu/pipeline_cache.cpp
  gpu/memory.cpp
  gpu/offscreen_target.cpp
  gpu/pipeline.cpp
  gpu/commands.cpp
  gpu/descriptors.cpp
  gpu/render_pass.cpp
  gpu/texture.cpp
  gpu/swapchain.cpp
  render/material_bindings.cpp
  render/mesh_renderer.cpp
  render/material_pipelines.cpp
  render/offscreen_render.cpp
  render/vertex_capture.cpp
  render/vs_skin_scene.cpp
  render/vs_skin_renderer.cpp
  render/vs_skin_capture.cpp
  render/skinning_check.cpp
  render/overlay_renderer.cpp
  render/scene_renderer.cpp
)
skinview_header_tree(engine DIRECTORIES engine/gpu engine/render)
target_compile_definitions(engine PUBLIC
  VK_NO_PROTOTYPES)                # every entry point comes from gpu/loader.hpp
target_link_libraries(engine
  PUBLIC engine_core Vulkan::Headers $<BUILD_INTERFACE:skinview_shaders>
  PRIVATE $<BUILD_INTERFACE:skinview_warnings> fmt::fmt nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads)
