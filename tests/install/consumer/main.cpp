// consumer OUT.png: the built-in arm at 1 s, skinned by the engine's CPU
// skinner and rendered offscreen at 160x120 through the engine's frame path
// (render::renderStill), written as PNG. Exit 1 with the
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
  render::StillRequest request;  // CPU skinning, the default look and camera
  request.size = {160, 120};
  request.animation = size_t{0};
  request.seconds = 1.0f;
  Result<image::Rgba8Image> picture = render::renderStill(context->device, *runtime, request);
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
