// The OBJ writer: what it writes reads back (with the test parser) to the
// same counts, values (bit for bit) and faces; bad meshes are refused.
#include <cfloat>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/model/obj_writer.hpp"
#include "tests/model/model_compare.hpp"
#include "tests/model/obj_test_parser.hpp"
#include "tests/model/test_output_dir.hpp"

namespace skinview::model {
namespace {

using skinview::testing::ParsedObj;
using skinview::testing::parseObj;
using skinview::testing::sameVec;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "expected \"" << (needle) << "\" in:\n" << (haystack)

struct TestMesh {
  std::vector<glm::vec3> positions{
      {0.0f, 0.0f, 0.0f}, {1.0f / 3.0f, -0.0f, 2.5e-20f}, {FLT_MAX, -FLT_MIN, 1.4e-45f}, {-7.125f, 16777216.0f, 0.1f}};
  std::vector<glm::vec3> normals{{0.0f, 0.0f, 1.0f}, {0.6f, 0.8f, 0.0f}, {0.0f, -1.0f, 0.0f}, {1.0f, 0.0f, 0.0f}};
  std::vector<glm::vec2> texcoords{{0.0f, 0.0f}, {1.0f, 0.0f}, {0.1f, 0.9f}, {1.0f / 7.0f, 1.0f}};
  std::vector<uint32_t> indices{0, 1, 2, 2, 3, 0, 3, 3, 1};

  ObjMeshView view() const { return {positions, normals, texcoords, indices}; }
};

TEST(ObjWriter, OutputParsesBackToTheSameValuesAndFaces) {
  const TestMesh m;
  Result<std::string> text = formatObj(m.view(), "first line\nsecond line");
  ASSERT_TRUE(text) << text.error();
  const ParsedObj obj = parseObj(*text);
  ASSERT_EQ(obj.error, "") << *text;
  EXPECT_EQ(obj.comments, (std::vector<std::string>{"first line", "second line"}));
  ASSERT_EQ(obj.positions.size(), m.positions.size());
  ASSERT_EQ(obj.normals.size(), m.normals.size());
  ASSERT_EQ(obj.texcoords.size(), m.texcoords.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    EXPECT_TRUE(sameVec<3>(obj.positions[i], m.positions[i])) << "position " << i;
    EXPECT_TRUE(sameVec<3>(obj.normals[i], m.normals[i])) << "normal " << i;
    EXPECT_TRUE(sameVec<2>(obj.texcoords[i], m.texcoords[i])) << "texcoord " << i;
  }
  ASSERT_EQ(obj.faces.size(), m.indices.size() / 3);
  for (size_t f = 0; f < obj.faces.size(); ++f) {
    for (size_t c = 0; c < 3; ++c) {
      const auto expected = static_cast<int64_t>(m.indices[f * 3 + c]) + 1;
      EXPECT_EQ(obj.faces[f][c].v, expected);
      EXPECT_EQ(obj.faces[f][c].vt, expected);
      EXPECT_EQ(obj.faces[f][c].vn, expected);
    }
  }
  EXPECT_CONTAINS(*text, "\nf 1/1/1 2/2/2 3/3/3\n");
  EXPECT_CONTAINS(*text, "\nv 0.333333343 -0 2.49999992e-20\n");  // %.9g
}

TEST(ObjWriter, FaceFormsFollowTheAttributesGiven) {
  const TestMesh m;
  ObjMeshView v = m.view();
  v.texcoords = {};
  Result<std::string> normalsOnly = formatObj(v);
  ASSERT_TRUE(normalsOnly);
  EXPECT_CONTAINS(*normalsOnly, "\nf 1//1 2//2 3//3\n");
  EXPECT_EQ(normalsOnly->find("vt "), std::string::npos);
  v = m.view();
  v.normals = {};
  Result<std::string> texOnly = formatObj(v);
  ASSERT_TRUE(texOnly);
  EXPECT_CONTAINS(*texOnly, "\nf 1/1 2/2 3/3\n");
  v.texcoords = {};
  Result<std::string> bare = formatObj(v);
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->rfind("v 0 0 0\n", 0), 0u);
  EXPECT_CONTAINS(*bare, "\nf 1 2 3\n");
  EXPECT_EQ(parseObj(*bare).error, "");
  EXPECT_EQ(parseObj(*bare).faces.size(), 3u);
}

TEST(ObjWriter, RefusesInconsistentMeshes) {
  const TestMesh m;
  ObjMeshView v = m.view();
  const std::vector<uint32_t> badIndex{0, 1, 4};
  v.indices = badIndex;
  Result<std::string> r = formatObj(v);
  ASSERT_FALSE(r);
  EXPECT_CONTAINS(r.error(), "index 2 (triangle 0) is 4, out of range for 4 vertices");
  v = m.view();
  const std::vector<uint32_t> partial{0, 1};
  v.indices = partial;
  ASSERT_FALSE(formatObj(v));
  v = m.view();
  v.normals = std::span<const glm::vec3>(m.normals).first(2);
  r = formatObj(v);
  ASSERT_FALSE(r);
  EXPECT_CONTAINS(r.error(), "2 normals for 4 positions");
}

TEST(ObjWriter, WritesAFileAndNamesThePathOnFailure) {
  const std::string dir = skinview::testing::freshModelTestDir("obj-writer");
  const TestMesh m;
  ASSERT_TRUE(writeObj(dir + "/mesh.obj", m.view(), "test"));
  std::ifstream in(dir + "/mesh.obj");
  std::stringstream ss;
  ss << in.rdbuf();
  EXPECT_EQ(ss.str(), *formatObj(m.view(), "test"));
  // A missing folder is made; a folder that is a file is an error naming it.
  ASSERT_TRUE(writeObj(dir + "/new/mesh.obj", m.view()));
  Result<void> bad = writeObj(dir + "/mesh.obj/inner.obj", m.view());
  ASSERT_FALSE(bad);
  EXPECT_CONTAINS(bad.error(), "cannot create folder '" + dir + "/mesh.obj' for '" + dir + "/mesh.obj/inner.obj'");
}

}  // namespace
}  // namespace skinview::model
