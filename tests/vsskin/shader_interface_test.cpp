// The interface annotations: our shaders' headers, a sidecar file, and every
// malformed line refused with the file and line named.
#include <string>

#include <gtest/gtest.h>

#include "engine/vsskin/shader_interface.hpp"

namespace skinview::vsskin {
namespace {

const std::string kShaders = std::string(SKINVIEW_SOURCE_DIR) + "/shaders/skin/";

TEST(ShaderInterface, OurShadersDescribeThemselves) {
  for (const char* name :
       {"skin1_dx9.vsh", "skin2_dx9.vsh", "skin3_dx9.vsh", "skin4_dx9.vsh", "skin8_dx9.vsh", "skin2_dx8.vsh", "skin4_dx8.vsh"}) {
    Result<ShaderInterface> s = loadShaderInterface(kShaders + name);
    ASSERT_TRUE(s) << s.error();
    EXPECT_EQ(s->paletteFirst, 9u) << name;
    EXPECT_EQ(s->registersPerBone, 3u) << name;
    EXPECT_EQ(s->transformFirst, 1u) << name;
    EXPECT_EQ(s->positionInput, 0u);
    EXPECT_EQ(s->indicesInput, 2u);
    // (96 - 9) / 3 = 29 bones with the default budget, (256 - 9) / 3 = 82 with 256.
    EXPECT_EQ(s->bonesPerBatch(96), 29u) << name;
    EXPECT_EQ(s->bonesPerBatch(256), 82u) << name;
    const bool dx8 = std::string(name).find("dx8") != std::string::npos;
    EXPECT_EQ(s->indexFormat, dx8 ? IndexFormat::D3DColor : IndexFormat::UByte4) << name;
  }
}

TEST(ShaderInterface, TheEightBoneShaderNamesItsSecondRegisters) {
  Result<ShaderInterface> s = loadShaderInterface(kShaders + "skin8_dx9.vsh");
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->influences, 8u);
  EXPECT_EQ(s->weightsInput, 1u);
  EXPECT_EQ(s->weightsInput2, 4u);
  EXPECT_EQ(s->indicesInput, 2u);
  EXPECT_EQ(s->indicesInput2, 5u);
  EXPECT_EQ(s->indexFormat, IndexFormat::UByte4);
  EXPECT_EQ(s->bonesPerBatch(96), 29u);
}

TEST(ShaderInterface, SidecarFileWithAPaletteBelowOtherConstants) {
  // A DX8 SDK layout: palette from c9 in view space with 4 registers per
  // bone, projection in c2..c5 as columns, literal c0.
  const char* text =
      "# DirectX 8 SDK skinmesh4.vsh\n"
      "input position v0\ninput weights v1\ninput indices v2 float premultiplied\ninput normal v3\n"
      "influences 4\npalette c9 rows=4 space=view\nprojection c2 layout=columns\n"
      "light-direction c1\ndiffuse c8\nambient c7\nliteral c0 1 0 0 1020.01\n";
  Result<ShaderInterface> s = parseShaderInterface(text, "sdk.binding", true);
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->paletteSpace, PaletteSpace::View);
  EXPECT_EQ(s->transformLayout, MatrixLayout::Columns);
  EXPECT_EQ(s->registersPerBone, 4u);
  EXPECT_TRUE(s->indicesPremultiplied);
  EXPECT_EQ(s->bonesPerBatch(96), 21u);  // (96 - 9) / 4
  ASSERT_EQ(s->literals.size(), 1u);
  EXPECT_FLOAT_EQ(s->literals[0].value.w, 1020.01f);
}

TEST(ShaderInterface, PaletteStopsAtTheNextReservedRegister) {
  const char* text =
      "input position v0\ninput indices v2\ninfluences 1\npalette c0\nviewprojection c60\n";
  Result<ShaderInterface> s = parseShaderInterface(text, "low.binding", true);
  ASSERT_TRUE(s) << s.error();
  EXPECT_EQ(s->bonesPerBatch(96), 20u);  // c0..c59
}

struct BadCase {
  const char* text;
  const char* message;
};

TEST(ShaderInterface, MalformedLinesNameFileAndLine) {
  const BadCase cases[] = {
      {"palette c300\n", "bad.binding:1: 'c300' is not a c register"},
      {"input position v16\n", "bad.binding:1: 'v16' is not a v register"},
      {"input indices v2 bgra\n", "index format 'bgra'"},
      {"input indices v2 ubyte4 premultiplied\n", "only float indices can be premultiplied"},
      {"influences 9\n", "influences must be a whole number from 1 to 8"},
      {"influences 2.5\n", "influences must be a whole number from 1 to 8"},
      {"input indices2 v5 ubyte4 premultiplied\n", "indices2 takes the first indices' options"},
      {"palette c9 rows=5\n", "rows must be 3 or 4"},
      {"palette c9 colour=red\n", "unknown option 'colour'"},
      {"viewprojection c253\n", "needs four registers"},
      {"literal c0 1 2 three 4\n", "'three' is not a number"},
      {"frobnicate c1\n", "unknown entry 'frobnicate'"},
      {"input elbow v4\n", "unknown input 'elbow'"},
  };
  for (const BadCase& c : cases) {
    Result<ShaderInterface> s = parseShaderInterface(c.text, "bad.binding", true);
    ASSERT_FALSE(s) << c.text;
    EXPECT_NE(s.error().find(c.message), std::string::npos) << c.text << " -> " << s.error();
  }
  // Incomplete or overlapping descriptions.
  const BadCase whole[] = {
      {"input position v0\ninput indices v2\ninfluences 1\nviewprojection c1\n", "no 'palette' entry"},
      {"input position v0\ninput indices v2\ninfluences 2\npalette c9\nviewprojection c1\n", "needs an 'input weights'"},
      {"input position v0\ninput indices v2\ninfluences 1\npalette c9\n", "no 'viewprojection'"},
      {"input position v0\ninput indices v2\ninfluences 1\npalette c9\nviewprojection c1\nliteral c3 0 0 0 0\n",
       "c3 is both the transform matrix and a literal"},
      {"", "the interface file is empty"},
      // Past four bones: the second registers (and only then).
      {"input position v0\ninput weights v1\ninput indices v2\ninfluences 5\npalette c9\nviewprojection c1\n",
       "influences > 4 needs an 'input indices2' entry"},
      {"input position v0\ninput weights v1\ninput indices v2\ninput indices2 v5\ninfluences 6\npalette c9\n"
       "viewprojection c1\n",
       "influences > 5 needs an 'input weights2' entry"},
      {"input position v0\ninput weights v1\ninput indices v2\ninput indices2 v5\ninfluences 4\npalette c9\n"
       "viewprojection c1\n",
       "'input indices2' is for influences 5 to 8"},
      {"input position v0\ninput weights v1\ninput weights2 v4\ninput indices v2\ninput indices2 v5\ninfluences 5\n"
       "palette c9\nviewprojection c1\n",
       "'input weights2' is for influences 6 to 8"},
      {"input position v0\ninput weights v1\ninput weights2 v4\ninput indices v2 d3dcolor\ninput indices2 v5 ubyte4\n"
       "influences 8\npalette c9\nviewprojection c1\n",
       "indices2 are UBYTE4 but indices D3DCOLOR; both registers have one format"},
  };
  for (const BadCase& c : whole) {
    Result<ShaderInterface> s = parseShaderInterface(c.text, "bad.binding", true);
    ASSERT_FALSE(s) << c.text;
    EXPECT_NE(s.error().find(c.message), std::string::npos) << c.text << " -> " << s.error();
  }
  Result<ShaderInterface> none = parseShaderInterface("vs_1_1\nmov oPos, v0\n", "plain.vsh", false);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().find("plain.vsh: the shader has no interface annotations"), std::string::npos) << none.error();
}

}  // namespace
}  // namespace skinview::vsskin
