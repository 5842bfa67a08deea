#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vs11/input_mapping.hpp"

namespace vs11 {
namespace {

TEST(InputMapping, LocationTable) {
  EXPECT_EQ(attributeLocation(InputUsage::Position, 0), 0u);
  EXPECT_EQ(attributeLocation(InputUsage::BlendWeight, 0), 1u);
  EXPECT_EQ(attributeLocation(InputUsage::BlendIndices, 0), 2u);
  EXPECT_EQ(attributeLocation(InputUsage::Normal, 0), 3u);
  EXPECT_EQ(attributeLocation(InputUsage::PSize, 0), 4u);
  EXPECT_EQ(attributeLocation(InputUsage::Color, 0), 5u);
  EXPECT_EQ(attributeLocation(InputUsage::Color, 1), 6u);
  for (uint32_t i = 0; i < 8; ++i) EXPECT_EQ(attributeLocation(InputUsage::TexCoord, i), 7u + i);
  EXPECT_EQ(attributeLocation(InputUsage::Position, 1), 15u);
  EXPECT_EQ(attributeLocation(InputUsage::Normal, 1), 16u);
  EXPECT_EQ(attributeLocation(InputUsage::Tangent, 0), 17u);
  EXPECT_EQ(attributeLocation(InputUsage::Binormal, 0), 18u);
  EXPECT_FALSE(attributeLocation(InputUsage::TexCoord, 8).has_value());
}

TEST(InputMapping, TableLocationsAreUniqueAndBelowLimit) {
  std::vector<bool> used(kMaxAttributeLocations, false);
  for (int u = 0; u <= static_cast<int>(InputUsage::Sample); ++u)
    for (uint32_t i = 0; i <= kMaxUsageIndex; ++i) {
      auto loc = attributeLocation(static_cast<InputUsage>(u), i);
      if (!loc) continue;
      ASSERT_LT(*loc, kMaxAttributeLocations);
      EXPECT_FALSE(used[*loc]) << "location " << *loc << " twice";
      used[*loc] = true;
    }
}

TEST(InputMapping, Dx8ConventionMatchesTable) {
  for (uint32_t r = 0; r < kInputRegisters; ++r) {
    InputSemantic s = dx8ConventionSemantic(r);
    EXPECT_EQ(attributeLocation(s.usage, s.usageIndex), r) << r;
  }
  EXPECT_EQ(dx8ConventionSemantic(5), (InputSemantic{InputUsage::Color, 0}));
  EXPECT_EQ(dx8ConventionSemantic(14), (InputSemantic{InputUsage::TexCoord, 7}));
  EXPECT_EQ(dx8ConventionSemantic(15), (InputSemantic{InputUsage::Position, 1}));
}

TEST(InputMapping, UsageNamesCaseInsensitive) {
  EXPECT_EQ(findUsage("TEXCOORD"), InputUsage::TexCoord);
  EXPECT_EQ(findUsage("positiont"), InputUsage::PositionT);
  EXPECT_FALSE(findUsage("diffuse").has_value());
  EXPECT_EQ(usageName(InputUsage::BlendIndices), "blendindices");
}

TEST(InputMapping, ParseOverrides) {
  auto r = parseInputOverrides("v2=blendindices, v3 = NORMAL ,v7=texcoord0,v8=texcoord3");
  ASSERT_TRUE(r.error.empty()) << r.error;
  ASSERT_EQ(r.overrides.size(), 4u);
  EXPECT_EQ(r.overrides[0].reg, 2u);
  EXPECT_EQ(r.overrides[0].semantic, (InputSemantic{InputUsage::BlendIndices, 0}));
  EXPECT_EQ(r.overrides[1].semantic, (InputSemantic{InputUsage::Normal, 0}));
  EXPECT_EQ(r.overrides[3].semantic, (InputSemantic{InputUsage::TexCoord, 3}));
  EXPECT_TRUE(parseInputOverrides("").overrides.empty());
}

TEST(InputMapping, ParseOverrideErrors) {
  EXPECT_NE(parseInputOverrides("v2").error.find("expected vN=usage"), std::string::npos);
  EXPECT_NE(parseInputOverrides("v16=normal").error.find("not an input register"), std::string::npos);
  EXPECT_NE(parseInputOverrides("r1=normal").error.find("not an input register"), std::string::npos);
  EXPECT_NE(parseInputOverrides("v1=diffuse").error.find("unknown input usage"), std::string::npos);
  EXPECT_NE(parseInputOverrides("v1=texcoord16").error.find("unknown input usage"), std::string::npos);
  EXPECT_NE(parseInputOverrides("v1=normal,v1=color").error.find("mapped twice"), std::string::npos);
}

TEST(InputMapping, Dx9BindsByDeclaration) {
  Program p = test::compileOk("vs_1_1\ndcl_texcoord0 v0\ndcl_position v5\nmov oPos, v5\nmov oT0, v0\n");
  auto b = resolveInputBindings(p);
  EXPECT_TRUE(b[0].used);
  EXPECT_EQ(b[0].location, 7u);
  EXPECT_EQ(b[5].location, 0u);
  EXPECT_FALSE(b[1].used);
}

TEST(InputMapping, Dx8UsesConventionForReadRegisters) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\nmov oD0, v5\n");
  auto b = resolveInputBindings(p);
  EXPECT_TRUE(b[0].used);
  EXPECT_TRUE(b[5].used);
  EXPECT_EQ(b[5].semantic, (InputSemantic{InputUsage::Color, 0}));
  EXPECT_EQ(b[5].location, 5u);
  EXPECT_FALSE(b[1].used);
}

TEST(InputMapping, OverridesReplaceConvention) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\nmov oT0, v3\n");
  auto o = parseInputOverrides("v3=texcoord0,v4=normal");
  auto b = resolveInputBindings(p, o.overrides);
  EXPECT_EQ(b[3].semantic, (InputSemantic{InputUsage::TexCoord, 0}));
  EXPECT_EQ(b[3].location, 7u);
  EXPECT_TRUE(b[4].used);
  EXPECT_EQ(b[4].location, 3u);
}

}  // namespace
}  // namespace vs11
