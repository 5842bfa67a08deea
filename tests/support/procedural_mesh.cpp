#include "tests/support/procedural_mesh.hpp"

#include <cmath>
#include <vector>

#include <glm/gtc/constants.hpp>

namespace skinview::scene {
namespace {

// A ring of vertices: centre, frame (n, b) spanning its plane, and the axis t.
struct Ring {
  glm::vec3 center;
  glm::vec3 n, b, t;
  float radius;
  float normalTilt;  // component of the surface normal along t (cap curvature, taper)
};

glm::vec3 anyPerpendicular(glm::vec3 t) {
  glm::vec3 axis = std::abs(t.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(t, axis));
}

}  // namespace

Mesh makeSweptTube(std::span<const TubeSample> path, uint32_t sides, uint32_t capRings) {
  if (path.size() < 2 || sides < 3) return {};
  const size_t count = path.size();

  // Tangents by central differences; frames by parallel transport.
  std::vector<glm::vec3> tangents(count);
  for (size_t i = 0; i < count; ++i) {
    glm::vec3 ahead = path[std::min(i + 1, count - 1)].point;
    glm::vec3 behind = path[i == 0 ? 0 : i - 1].point;
    tangents[i] = glm::normalize(ahead - behind);
  }
  std::vector<Ring> rings;
  glm::vec3 n = anyPerpendicular(tangents[0]);

  auto addCap = [&](const Ring& end, float direction, bool atStart) {
    // Hemisphere rings from the pole toward the tube end (or away from it).
    for (uint32_t k = 0; k < capRings; ++k) {
      uint32_t step = atStart ? k : capRings - 1 - k;
      float phi = glm::half_pi<float>() * static_cast<float>(capRings - step) / static_cast<float>(capRings + 1);
      Ring r = end;
      r.center = end.center + direction * end.t * (end.radius * std::sin(phi));
      r.radius = end.radius * std::cos(phi);
      r.normalTilt = direction * std::sin(phi);
      rings.push_back(r);
    }
  };

  std::vector<Ring> body;
  for (size_t i = 0; i < count; ++i) {
    glm::vec3 t = tangents[i];
    n = glm::normalize(n - glm::dot(n, t) * t);
    float ahead = path[std::min(i + 1, count - 1)].radius;
    float behind = path[i == 0 ? 0 : i - 1].radius;
    float run = glm::length(path[std::min(i + 1, count - 1)].point - path[i == 0 ? 0 : i - 1].point);
    float slope = run > 0.0f ? (ahead - behind) / run : 0.0f;  // dr/ds
    body.push_back(Ring{path[i].point, n, glm::cross(t, n), t, path[i].radius, -slope});
  }

  addCap(body.front(), -1.0f, true);
  rings.insert(rings.end(), body.begin(), body.end());
  addCap(body.back(), 1.0f, false);

  Mesh mesh;
  // Poles close the caps.
  const glm::vec3 startPole = body.front().center - body.front().t * body.front().radius;
  const glm::vec3 endPole = body.back().center + body.back().t * body.back().radius;
  mesh.vertices.push_back({startPole, -body.front().t});
  for (const Ring& r : rings) {
    for (uint32_t s = 0; s < sides; ++s) {
      float angle = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(sides);
      glm::vec3 radial = std::cos(angle) * r.n + std::sin(angle) * r.b;
      glm::vec3 normal = glm::normalize(radial * std::sqrt(std::max(0.0f, 1.0f - r.normalTilt * r.normalTilt)) +
                                        r.t * r.normalTilt);
      mesh.vertices.push_back({r.center + r.radius * radial, normal});
    }
  }
  mesh.vertices.push_back({endPole, body.back().t});

  const uint32_t ringCount = static_cast<uint32_t>(rings.size());
  const uint32_t last = static_cast<uint32_t>(mesh.vertices.size() - 1);
  auto at = [&](uint32_t ring, uint32_t side) { return 1 + ring * sides + side % sides; };
  for (uint32_t s = 0; s < sides; ++s) {  // start cap fan, facing -t
    mesh.indices.insert(mesh.indices.end(), {0u, at(0, s + 1), at(0, s)});
  }
  for (uint32_t r = 0; r + 1 < ringCount; ++r) {
    for (uint32_t s = 0; s < sides; ++s) {
      uint32_t a = at(r, s), b = at(r, s + 1), c = at(r + 1, s), d = at(r + 1, s + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  }
  for (uint32_t s = 0; s < sides; ++s) {  // end cap fan, facing +t
    mesh.indices.insert(mesh.indices.end(), {last, at(ringCount - 1, s), at(ringCount - 1, s + 1)});
  }
  return mesh;
}

Mesh makeStaticArmMesh() {
  // Upper arm along +x from the shoulder, a rounded 90 degree elbow, forearm up +y.
  std::vector<TubeSample> path;
  const float upperLength = 1.0f, foreLength = 0.9f, bend = 0.18f;
  const uint32_t straight = 12, arc = 10;
  for (uint32_t i = 0; i < straight; ++i) {
    float s = static_cast<float>(i) / static_cast<float>(straight);
    // A bicep bulge in the middle of the upper arm.
    float bulge = 0.035f * std::exp(-std::pow((s - 0.55f) / 0.2f, 2.0f));
    path.push_back({{s * (upperLength - bend), 0.0f, 0.0f}, 0.15f - 0.02f * s + bulge});
  }
  for (uint32_t i = 0; i <= arc; ++i) {
    float a = glm::half_pi<float>() * static_cast<float>(i) / static_cast<float>(arc);
    glm::vec3 centre{upperLength - bend, bend, 0.0f};
    path.push_back({centre + bend * glm::vec3(std::sin(a), -std::cos(a), 0.0f), 0.13f - 0.01f * (a / 1.5708f)});
  }
  for (uint32_t i = 1; i <= straight; ++i) {
    float s = static_cast<float>(i) / static_cast<float>(straight);
    path.push_back({{upperLength, bend + s * (foreLength - bend), 0.0f}, 0.12f - 0.045f * s});
  }
  return makeSweptTube(path, 32, 6);
}

}  // namespace skinview::scene
