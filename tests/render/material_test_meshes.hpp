#pragma once
// Meshes and light for the material tests (textured_mesh_test.cpp,
// material_modes_test.cpp): quads in clip space with a material each, a
// checker texture, and "flat light" (ambient 1 from every side, no key light,
// no highlight), where mesh.frag writes the albedo unchanged. A quad that
// fills clip space makes pixel (x, y) of a W x H image sample texcoord
// ((x + 0.5) / W, (y + 0.5) / H) of a quad whose texcoords run 0..1.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/render/mesh_renderer.hpp"
#include "engine/render/offscreen_render.hpp"
#include "engine/scene/mesh.hpp"
#include "tests/support/gpu_test_context.hpp"

namespace skinview::testing::materials {

struct Rgba {
  uint8_t r, g, b, a;
};

inline constexpr Rgba kWhite{255, 255, 255, 255};
inline constexpr Rgba kBlack{0, 0, 0, 255};
inline constexpr Rgba kOrange{188, 64, 0, 255};  // sRGB; 188 decodes to ~0.503 linear
inline constexpr Rgba kGreen{0, 200, 60, 255};

// An n x n checker: texel (column i, row j) is `even` when i + j is even.
inline scene::Texture checker(uint32_t n, Rgba even, Rgba odd, scene::TextureSampler sampler) {
  scene::Texture t;
  t.name = "checker";
  t.width = t.height = n;
  t.sampler = sampler;
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      const Rgba c = (i + j) % 2 == 0 ? even : odd;
      t.rgba.insert(t.rgba.end(), {c.r, c.g, c.b, c.a});
    }
  }
  return t;
}

// Sets texel (column i, row j); a distinct first texel makes the texture's
// orientation visible (a plain checker looks the same turned by 180 degrees).
inline void setTexel(scene::Texture& t, uint32_t i, uint32_t j, Rgba c) {
  uint8_t* p = t.rgba.data() + (size_t{j} * t.width + i) * 4;
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = c.a;
}

inline scene::TextureSampler nearestSampler(scene::TextureWrap wrap = scene::TextureWrap::Repeat) {
  scene::TextureSampler s;
  s.magFilter = s.minFilter = scene::TextureFilter::Nearest;
  s.mipmapFilter = std::nullopt;
  s.wrapS = s.wrapT = wrap;
  return s;
}

// Appends the rectangle [x0, x1] x [y0, y1] at z = 0 facing +z (counter-
// clockwise in y-up terms) with texcoords u0..u1 left to right and v0..v1 top
// to bottom, one colour at every corner, as one submesh with `material`.
inline void addQuad(scene::Mesh& mesh, glm::vec2 lo, glm::vec2 hi, glm::vec2 uv0, glm::vec2 uv1, glm::vec4 color,
             std::optional<uint32_t> material) {
  const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
  const glm::vec3 n{0.0f, 0.0f, 1.0f};
  mesh.vertices.push_back({{lo.x, lo.y, 0.0f}, n, {uv0.x, uv1.y}, color});
  mesh.vertices.push_back({{hi.x, lo.y, 0.0f}, n, {uv1.x, uv1.y}, color});
  mesh.vertices.push_back({{hi.x, hi.y, 0.0f}, n, {uv1.x, uv0.y}, color});
  mesh.vertices.push_back({{lo.x, hi.y, 0.0f}, n, {uv0.x, uv0.y}, color});
  const uint32_t first = static_cast<uint32_t>(mesh.indices.size());
  mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  mesh.submeshes.push_back({first, 6, material});
}

// One full-screen quad, texcoords uv0..uv1, material 0 over `texture`.
inline scene::Mesh texturedQuad(scene::Texture texture, glm::vec2 uv0 = {0, 0}, glm::vec2 uv1 = {1, 1}) {
  auto library = std::make_shared<scene::MaterialLibrary>();
  library->textures.push_back(std::move(texture));
  library->materials.push_back({"textured", glm::vec4(1.0f), 0u});
  scene::Mesh mesh;
  mesh.materials = library;
  addQuad(mesh, {-1, -1}, {1, 1}, uv0, uv1, glm::vec4(1.0f), 0u);
  return mesh;
}

// Identity transforms (the mesh is in clip space) and light that makes
// mesh.frag output its albedo: ambient 1 from both hemispheres, no key light,
// no highlight.
inline shared::FrameUniforms flatLight() {
  shared::FrameUniforms u{};
  u.viewProjection = u.model = u.normalMatrix = glm::mat4(1.0f);
  u.lightDirection = glm::vec4(0.0f, 0.0f, -1.0f, 0.0f);
  u.lightColor = glm::vec4(0.0f);
  u.ambientSky = u.ambientGround = glm::vec4(1.0f);
  u.baseColor = glm::vec4(0.86f, 0.62f, 0.50f, 0.0f);
  u.cameraPosition = glm::vec4(0.0f, 0.0f, 2.0f, 1.0f);
  return u;
}

// `mesh` drawn with `light` (flat light unless told) over `clear`.
inline image::Rgba8Image renderFlat(const scene::Mesh& mesh, VkExtent2D size,
                                    const shared::FrameUniforms& light = flatLight(),
                                    glm::vec4 clear = {0.0f, 0.0f, 0.0f, 1.0f}) {
  gpu::GpuContext* ctx = skinview::testing::gpuContext();
  if (ctx == nullptr) return {};
  auto target = render::OffscreenRenderer::create(ctx->device, size);
  if (!target) {
    ADD_FAILURE() << target.error();
    return {};
  }
  render::MeshRenderer renderer = render::MeshRenderer::create(ctx->device, target->target().renderPass(), mesh);
  renderer.setUniforms(light);
  return target->render(renderer, clear);
}

}  // namespace skinview::testing::materials
