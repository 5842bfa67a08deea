#pragma once
// Random rigs and palettes for the skinning tests (skinning_test.cpp,
// parallel_skinning_test.cpp).
#include <cstdint>
#include <random>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/skin/skinning.hpp"
#include "engine/skin/skinning_kernels.hpp"

namespace skinview::skin::test {

using detail::Kernel;

struct Rig {
  uint32_t influences = 4;
  std::vector<glm::vec3> positions, normals;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  SkinningInput input() const { return {influences, joints, weights, positions, normals}; }
};

inline Rig randomRig(std::mt19937& rng, size_t vertices, uint32_t influences, uint16_t bones) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Rig r;
  r.influences = influences;
  for (size_t v = 0; v < vertices; ++v) {
    r.positions.push_back({u(rng) * 2.0f, u(rng) * 2.0f, u(rng) * 2.0f});
    r.normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.0f, 0.0f, 1.5f)));
    float sum = 0.0f;
    std::vector<float> w(influences);
    for (float& x : w) sum += (x = u(rng) + 1.0f);
    for (uint32_t i = 0; i < influences; ++i) {
      r.joints.push_back(static_cast<uint16_t>(std::uniform_int_distribution<int>(0, bones - 1)(rng)));
      r.weights.push_back(w[i] / sum);
    }
  }
  return r;
}

inline std::vector<Kernel> supportedKernels() {
  std::vector<Kernel> kernels;
  for (Kernel k : {Kernel::Scalar, Kernel::Sse2, Kernel::Avx2, Kernel::Avx512}) {
    if (detail::kernelSupported(k)) kernels.push_back(k);
  }
  return kernels;
}

inline std::vector<glm::mat4> randomPalette(std::mt19937& rng, uint16_t bones, bool scale) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<glm::mat4> p;
  for (uint16_t b = 0; b < bones; ++b) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng)));
    m = glm::rotate(m, u(rng) * 3.0f, glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.01f)));
    if (scale) m = glm::scale(m, glm::vec3(1.0f) + 0.4f * glm::vec3(u(rng), u(rng), u(rng)));
    p.push_back(m);
  }
  return p;
}

}  // namespace skinview::skin::test
