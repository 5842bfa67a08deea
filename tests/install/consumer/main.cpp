// consumer OUT.png: the built-in arm at 1 s, skinned by the engine's CPU
// skinner and rendered offscreen at 160x120, written as PNG. Exit 1 with the
// reason on any failure.
#include <cstdio>

#include "engine/gpu/device.hpp"
#include "engine/image/png_io.hpp"
#include "engine/render/offscreen_render.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/skinned_runtime.hpp"

int main(int argc, char** argv) {
  using namespace skinview;
  if (argc != 2) {
    std::fprintf(stderr, "usage: consumer OUT.png\n");
    return 2;
  }
  Result<gpu::GpuContext> context = gpu::createGpuContext({});
  if (!context) {
    std::fprintf(stderr, "consumer: %s\n", context.error().c_str());
    return 1;
  }
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(scene::makeArmModel());
  if (!runtime) {
    std::fprintf(stderr, "consumer: %s\n", runtime.error().c_str());
    return 1;
  }
  Result<scene::PosedMesh> posed = scene::poseReference(*runtime, size_t{0}, 1.0f);
  if (!posed) {
    std::fprintf(stderr, "consumer: %s\n", posed.error().c_str());
    return 1;
  }
  render::StillOptions options;
  options.size = {160, 120};
  Result<image::Rgba8Image> picture = render::renderStill(context->device, scene::toStaticMesh(*runtime, *posed), options);
  if (!picture) {
    std::fprintf(stderr, "consumer: %s\n", picture.error().c_str());
    return 1;
  }
  if (Result<void> written = image::writePng(argv[1], *picture, {}); !written) {
    std::fprintf(stderr, "consumer: %s\n", written.error().c_str());
    return 1;
  }
  std::printf("consumer: wrote %s (%ux%u)\n", argv[1], picture->width, picture->height);
  return 0;
}
