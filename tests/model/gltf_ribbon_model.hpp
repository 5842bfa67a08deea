#pragma once
// A skinned ribbon with many influences per vertex, written by the tests
// that need one (a character exported with "all bone influences" has such
// vertices): a strip two vertices wide and `rows` high along +y, over a chain
// of `joints` joints 1/(joints) apart along +y. Every vertex is weighted by
// every joint with a Gaussian of its distance to the joint (normalised to
// sum to 1), so each vertex has `joints` influences, spread over ceil(joints
// / 4) JOINTS_n/WEIGHTS_n sets. One animation, "bend" (1 s, LINEAR): each
// joint turns about z from 0 to `bendDegrees`.
//
// With `morphs`, the ribbon has two morph targets as a character's corrective
// shapes would: "bulge" lifts the middle out of the plane (z += 0.15 g(y),
// g a Gaussian about y = 0.5, its normals tilted by (0, -0.3 g'(y), 0)) and
// "flare" widens the top (x += 0.25 x y / 0.1); the default weights are
// (0, 1), and "bend" also takes them from (0, 1) to (1, 0), LINEAR.
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "tests/model/gltf_test_support.hpp"

namespace skinview::testing::gltf {

inline Builder makeRibbonGltf(uint32_t joints, uint32_t rows = 33, float bendDegrees = 20.0f, bool morphs = false) {
  Builder b;
  const double spacing = 1.0 / static_cast<double>(joints);
  // Nodes 0..joints-1: the chain; node `joints`: the mesh.
  std::vector<float> inverseBinds;
  for (uint32_t j = 0; j < joints; ++j) {
    Json node = {{"name", "j" + std::to_string(j)}, {"translation", {0.0, j == 0 ? 0.0 : spacing, 0.0}}};
    if (j + 1 < joints) node["children"] = Json::array({j + 1});
    b.doc["nodes"].push_back(node);
    const float y = static_cast<float>(spacing * j);
    inverseBinds.insert(inverseBinds.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -y, 0, 1});
  }
  Json jointList = Json::array();
  for (uint32_t j = 0; j < joints; ++j) jointList.push_back(j);
  const size_t ibm = b.addFloats(inverseBinds, "MAT4");
  b.doc["skins"] = Json::array({{{"joints", jointList}, {"inverseBindMatrices", ibm}}});

  std::vector<glm::vec3> positions;
  std::vector<float> normals;
  const uint32_t sets = (joints + 3) / 4;
  std::vector<std::vector<uint8_t>> jointSets(sets);
  std::vector<std::vector<float>> weightSets(sets);
  for (uint32_t r = 0; r < rows; ++r) {
    const float y = static_cast<float>(r) / static_cast<float>(rows - 1);
    for (float x : {-0.1f, 0.1f}) {
      positions.push_back({x, y, 0.0f});
      normals.insert(normals.end(), {0.0f, 0.0f, 1.0f});
      std::vector<double> w(joints);
      double sum = 0.0;
      for (uint32_t j = 0; j < joints; ++j) {
        const double d = (static_cast<double>(y) - spacing * j) / (2.0 * spacing);
        w[j] = std::exp(-d * d);
        sum += w[j];
      }
      for (uint32_t s = 0; s < sets; ++s) {
        for (uint32_t k = 0; k < 4; ++k) {
          const uint32_t j = 4 * s + k;
          jointSets[s].push_back(static_cast<uint8_t>(j < joints ? j : 0));
          weightSets[s].push_back(j < joints ? static_cast<float>(w[j] / sum) : 0.0f);
        }
      }
    }
  }
  std::vector<uint16_t> indices;
  for (uint16_t r = 0; r + 1u < rows; ++r) {
    const uint16_t a = static_cast<uint16_t>(2 * r), c = static_cast<uint16_t>(a + 2);
    indices.insert(indices.end(), {a, static_cast<uint16_t>(a + 1), c, static_cast<uint16_t>(a + 1),
                                   static_cast<uint16_t>(c + 1), c});
  }
  Json attributes = {{"POSITION", b.addPositions(positions)}, {"NORMAL", b.addFloats(normals, "VEC3")}};
  for (uint32_t s = 0; s < sets; ++s) {
    attributes["JOINTS_" + std::to_string(s)] = b.addUint8(jointSets[s], "VEC4");
    attributes["WEIGHTS_" + std::to_string(s)] = b.addFloats(weightSets[s], "VEC4");
  }
  Json primitive = {{"attributes", attributes}, {"indices", b.addUint16(indices, "SCALAR")}};
  if (morphs) {
    std::vector<float> bulge, bulgeNormals, flare;
    for (const glm::vec3& p : positions) {
      const double u = (static_cast<double>(p.y) - 0.5) / 0.2;
      const double g = std::exp(-u * u), slope = -2.0 * u / 0.2 * g;
      bulge.insert(bulge.end(), {0.0f, 0.0f, static_cast<float>(0.15 * g)});
      bulgeNormals.insert(bulgeNormals.end(), {0.0f, static_cast<float>(-0.3 * slope * 0.15), 0.0f});
      flare.insert(flare.end(), {static_cast<float>(0.25 * static_cast<double>(p.x) * static_cast<double>(p.y) / 0.1), 0.0f, 0.0f});
    }
    primitive["targets"] = Json::array({{{"POSITION", b.addFloats(bulge, "VEC3")}, {"NORMAL", b.addFloats(bulgeNormals, "VEC3")}},
                                        {{"POSITION", b.addFloats(flare, "VEC3")}}});
  }
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({primitive})}}});
  if (morphs) {
    b.doc["meshes"][0]["weights"] = {0.0, 1.0};
    b.doc["meshes"][0]["extras"] = {{"targetNames", {"bulge", "flare"}}};
  }
  b.doc["nodes"].push_back({{"name", "ribbon"}, {"mesh", 0}, {"skin", 0}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, joints}}}});
  b.doc["scene"] = 0;

  // The bend: every joint from the identity to bendDegrees about z.
  const glm::quat bent = glm::angleAxis(glm::radians(bendDegrees), glm::vec3(0, 0, 1));
  const size_t times = b.addFloats({0.0f, 1.0f}, "SCALAR");
  const size_t keys = b.addFloats({0, 0, 0, 1, bent.x, bent.y, bent.z, bent.w}, "VEC4");
  Json channels = Json::array();
  for (uint32_t j = 0; j < joints; ++j) channels.push_back({{"sampler", 0}, {"target", {{"node", j}, {"path", "rotation"}}}});
  Json samplers = Json::array({{{"input", times}, {"output", keys}, {"interpolation", "LINEAR"}}});
  if (morphs) {
    samplers.push_back({{"input", times}, {"output", b.addFloats({0, 1, 1, 0}, "SCALAR")}, {"interpolation", "LINEAR"}});
    channels.push_back({{"sampler", 1}, {"target", {{"node", joints}, {"path", "weights"}}}});
  }
  b.doc["animations"] = Json::array({{{"name", "bend"}, {"samplers", samplers}, {"channels", channels}}});
  return b;
}

}  // namespace skinview::testing::gltf
