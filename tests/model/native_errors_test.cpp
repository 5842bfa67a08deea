// Loader errors: every kind of bad file gives a Result error that names the
// file and the JSON path at fault; nothing throws, nothing crashes.
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/model/native_format.hpp"
#include "tests/model/test_models.hpp"
#include "tests/model/test_output_dir.hpp"

namespace skinview::model {
namespace {

using Json = nlohmann::json;
using skinview::testing::freshModelTestDir;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "expected \"" << (needle) << "\" in:\n" << (haystack)

// The small model as a JSON document, to be broken by each case.
Json smallDocument() {
  Result<std::string> text = formatNativeModel(skinview::testing::makeSmallModel());
  EXPECT_TRUE(text) << text.error();
  return text ? Json::parse(*text) : Json::object();
}

std::string writeFile(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

struct BadDocument {
  std::string name;                   // test name, and the file name
  std::function<void(Json&)> change;  // breaks the small model's document
  std::string field;                  // the JSON path the message must name
  std::string problem;                // and the problem
  NativeLimits limits = {};
};

void PrintTo(const BadDocument& c, std::ostream* os) { *os << c.name; }

class NativeLoadError : public ::testing::TestWithParam<BadDocument> {};

TEST_P(NativeLoadError, NamesTheFileAndTheField) {
  const BadDocument& c = GetParam();
  Json doc = smallDocument();
  c.change(doc);
  const std::string dir = freshModelTestDir("native-errors-" + c.name);
  const std::string path = writeFile(dir, c.name + ".skv.json", doc.dump(1));
  Result<scene::SkinnedModel> r = loadNativeModel(path, c.limits);
  ASSERT_FALSE(r) << c.name << " loaded";
  EXPECT_EQ(r.error().rfind(path + ": ", 0), 0u) << r.error();
  EXPECT_CONTAINS(r.error(), c.field);
  EXPECT_CONTAINS(r.error(), c.problem);
}

NativeLimits limitsWith(std::function<void(NativeLimits&)> f) {
  NativeLimits l;
  f(l);
  return l;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NativeLoadError,
    ::testing::Values(
        BadDocument{"WrongFormat", [](Json& d) { d["format"] = "gltf"; }, "format", "expected \"skinview-model\""},
        BadDocument{"NoFormat", [](Json& d) { d.erase("format"); }, "missing field format", "not a skinview model"},
        BadDocument{"FutureVersion", [](Json& d) { d["version"] = 2; }, "version", "version 2 is not supported"},
        BadDocument{"VersionString", [](Json& d) { d["version"] = "1"; }, "version", "expected an integer"},
        BadDocument{"TopLevelArray",
                    [](Json& d) {
                      d = Json::array({1, 2});
                    },
                    "top", "got an array"},
        BadDocument{"UnknownField", [](Json& d) { d["bones"][1]["lenght"] = 1; }, "bones[1].lenght", "unknown field"},
        BadDocument{"MissingParent", [](Json& d) { d["bones"][1].erase("parent"); }, "bones[1].parent",
                    "missing field"},
        BadDocument{"ParentString", [](Json& d) { d["bones"][2]["parent"] = "mid"; }, "bones[2].parent",
                    "expected an integer, got a string"},
        BadDocument{"ParentFraction", [](Json& d) { d["bones"][2]["parent"] = 1.5; }, "bones[2].parent",
                    "expected an integer, got a number with a fraction"},
        BadDocument{"ParentOutOfRange", [](Json& d) { d["bones"][2]["parent"] = 3; }, "bones[2].parent",
                    "3 is out of range (-1 to 2)"},
        BadDocument{"ParentHuge", [](Json& d) { d["bones"][2]["parent"] = 18446744073709551615ull; }, "bones[2].parent",
                    "out of range"},
        BadDocument{"NegativeLength", [](Json& d) { d["bones"][0]["length"] = -1; }, "bones[0].length", "negative"},
        BadDocument{"RotationThreeNumbers",
                    [](Json& d) {
                      d["bones"][1]["rotation"] = {0, 0, 1};
                    },
                    "bones[1].rotation", "expected an array of 4 numbers, got 3 elements"},
        BadDocument{"RotationElementMistyped", [](Json& d) { d["bones"][1]["rotation"][3] = true; },
                    "bones[1].rotation[3]", "expected a number, got a boolean"},
        BadDocument{"OffsetAndTranslation",
                    [](Json& d) {
                      d["bones"][1]["translation"] = {0, 1, 0};
                    },
                    "bones[1]", "both offset and translation"},
        BadDocument{"NoOffset", [](Json& d) { d["bones"][1].erase("offset"); }, "bones[1]",
                    "missing field offset (or translation)"},
        BadDocument{"BoneNameNumber", [](Json& d) { d["bones"][0]["name"] = 7; }, "bones[0].name", "expected a string"},
        BadDocument{"PositionShort",
                    [](Json& d) {
                      d["vertices"][2]["position"] = {1, 2};
                    },
                    "vertices[2].position", "expected an array of 3 numbers"},
        BadDocument{"NoNormal", [](Json& d) { d["vertices"][4].erase("normal"); }, "vertices[4].normal",
                    "missing field"},
        BadDocument{"JointOutOfRange", [](Json& d) { d["vertices"][0]["joints"][0] = 3; }, "vertices[0].joints[0]",
                    "3 is out of range (0 to 2)"},
        BadDocument{"JointNegative", [](Json& d) { d["vertices"][1]["joints"][1] = -1; }, "vertices[1].joints[1]",
                    "out of range"},
        BadDocument{"NegativeWeight", [](Json& d) { d["vertices"][1]["weights"][1] = -0.25; }, "vertices[1].weights[1]",
                    "-0.25 is negative"},
        BadDocument{"WeightOverFloatRange", [](Json& d) { d["vertices"][1]["weights"][0] = 1e39; },
                    "vertices[1].weights[0]", "out of the float range"},
        BadDocument{"ThirtyThreeInfluences",
                    [](Json& d) {
                      d["vertices"][3]["joints"] = Json::array();
                      d["vertices"][3]["weights"] = Json::array();
                      for (int k = 0; k < 33; ++k) {
                        d["vertices"][3]["joints"].push_back(k % 2);
                        d["vertices"][3]["weights"].push_back(1.0 / 33);
                      }
                    },
                    "vertices[3].joints", "33 influences, more than 32"},
        BadDocument{"WeightsUnpaired", [](Json& d) { d["vertices"][3]["weights"] = {1}; }, "vertices[3].weights",
                    "1 weights for 4 joints"},
        BadDocument{"TriangleIndexOutOfRange", [](Json& d) { d["triangles"][1][2] = 6; }, "triangles[1][2]",
                    "6 is out of range (0 to 5)"},
        BadDocument{"TriangleTwoCorners",
                    [](Json& d) {
                      d["triangles"][0] = {0, 1};
                    },
                    "triangles[0]", "expected an array of 3 vertex indices"},
        BadDocument{"TooManyVertices", [](Json&) {}, "vertices", "6 vertices, more than the limit of 5",
                    limitsWith([](NativeLimits& l) { l.maxVertices = 5; })},
        BadDocument{"TooManyBones", [](Json&) {}, "bones", "3 bones, more than the limit of 2",
                    limitsWith([](NativeLimits& l) { l.maxBones = 2; })},
        BadDocument{"TooManyTriangles", [](Json&) {}, "triangles", "4 triangles, more than the limit of 3",
                    limitsWith([](NativeLimits& l) { l.maxTriangles = 3; })},
        BadDocument{"TooManyKeys", [](Json&) {}, "animations[0].tracks[0].times", "3 keys, more than the limit of 2",
                    limitsWith([](NativeLimits& l) { l.maxKeysPerTrack = 2; })},
        BadDocument{"TooManyAnimations", [](Json&) {}, "animations", "2 animations, more than the limit of 1",
                    limitsWith([](NativeLimits& l) { l.maxAnimations = 1; })},
        BadDocument{"FileTooBig", [](Json&) {}, "bytes", "more than the limit of 100 bytes",
                    limitsWith([](NativeLimits& l) { l.maxFileBytes = 100; })},
        BadDocument{"KeyValuesUnpaired", [](Json& d) { d["animations"][0]["tracks"][0]["rotations"].erase(0); },
                    "animations[0].tracks[0].rotations", "2 values for 3 times"},
        BadDocument{"CubicSpline", [](Json& d) { d["animations"][1]["tracks"][0]["interpolation"] = "cubicspline"; },
                    "animations[1].tracks[0].interpolation", "cubicspline is not part of the native format"},
        BadDocument{"UnknownInterpolation", [](Json& d) { d["animations"][1]["tracks"][0]["interpolation"] = "cubic"; },
                    "animations[1].tracks[0].interpolation", "'cubic' is not an interpolation"},
        BadDocument{"KeyTimeMistyped", [](Json& d) { d["animations"][0]["tracks"][1]["times"][1] = nullptr; },
                    "animations[0].tracks[1].times[1]", "expected a number, got null"},
        BadDocument{"NegativeDuration", [](Json& d) { d["animations"][0]["duration"] = -2; }, "animations[0].duration",
                    "negative"},
        // Rules the runtime enforces (buildSkinnedRuntime), reported with the file name.
        BadDocument{"TrackNamesNoBone", [](Json& d) { d["animations"][0]["tracks"][0]["bone"] = "elbow"; }, "bend",
                    "elbow"},
        BadDocument{"DuplicateBoneNames", [](Json& d) { d["bones"][2]["name"] = "mid"; }, "mid", "mid"},
        BadDocument{"ParentAfterChild", [](Json& d) { d["bones"][0]["parent"] = 2; }, "root", "root"}),
    [](const ::testing::TestParamInfo<BadDocument>& p) { return p.param.name; });

TEST(NativeLoadErrorFile, MissingFileFolderAndHugeFile) {
  const std::string dir = freshModelTestDir("native-errors-file");
  Result<scene::SkinnedModel> missing = loadNativeModel(dir + "/missing.skv.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error(), dir + "/missing.skv.json: file not found");
  Result<scene::SkinnedModel> folder = loadNativeModel(dir);
  ASSERT_FALSE(folder);
  EXPECT_CONTAINS(folder.error(), dir + ": is a folder");
  // A sparse file over the default 256 MiB cap is refused before reading.
  const std::string huge = dir + "/huge.skv.json";
  std::ofstream(huge).put('{');
  std::filesystem::resize_file(huge, (256ull << 20) + 1);
  Result<scene::SkinnedModel> big = loadNativeModel(huge);
  ASSERT_FALSE(big);
  EXPECT_CONTAINS(big.error(), huge + ": 268435457 bytes, more than the limit of 268435456 bytes");
  std::filesystem::remove(huge);
}

TEST(NativeLoadErrorFile, NotJsonGivesTheBytePosition) {
  const std::string dir = freshModelTestDir("native-errors-json");
  struct Case {
    const char* name;
    std::string text;
    const char* message;
  };
  const Case cases[] = {
      {"truncated", R"({"format": "skinview-model", "version": )", "not JSON (byte 41)"},
      {"nan", R"({"format": "skinview-model", "version": 1, "bones": [NaN]})", "not JSON (byte 54)"},
      {"empty", "", "not JSON (byte 1)"},
      {"binary", std::string("\x89PNG\r\n\x1a\n", 8), "not JSON (byte 1)"},
      {"overflow", R"({"format": "skinview-model", "version": 1e999})", "number overflow"},
  };
  for (const Case& c : cases) {
    const std::string path = writeFile(dir, std::string(c.name) + ".skv.json", c.text);
    Result<scene::SkinnedModel> r = loadNativeModel(path);
    ASSERT_FALSE(r) << c.name;
    EXPECT_EQ(r.error().rfind(path + ": ", 0), 0u) << r.error();
    EXPECT_CONTAINS(r.error(), c.message);
  }
}

TEST(NativeLoadErrorFile, DeeplyNestedOrHostileInputDoesNotCrash) {
  // Refused by the depth cap before a document is built (it would take
  // about 50 bytes a level); a string of brackets is not nesting.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  Result<scene::SkinnedModel> r = parseNativeModel(deep, "deep.skv.json");
  ASSERT_FALSE(r);
  EXPECT_CONTAINS(r.error(), "deep.skv.json: the JSON nests deeper than 32 levels, the limit");
  const std::string atTheLimit = std::string(32, '[') + "\"[[[\\\"{{{\"" + std::string(32, ']');
  Result<scene::SkinnedModel> limit = parseNativeModel(atTheLimit, "limit.skv.json");
  ASSERT_FALSE(limit);
  EXPECT_CONTAINS(limit.error(), "limit.skv.json: expected a JSON object at the top");
  const std::string overTheLimit = std::string(33, '[') + std::string(33, ']');
  EXPECT_CONTAINS(parseNativeModel(overTheLimit, "over.skv.json").error(), "over.skv.json: the JSON nests deeper than 32 levels");
  Json doc = smallDocument();
  doc["vertices"] = Json::object({{"0", 1}});
  Result<scene::SkinnedModel> obj = parseNativeModel(doc.dump(), "o.skv.json");
  ASSERT_FALSE(obj);
  EXPECT_CONTAINS(obj.error(), "o.skv.json: vertices: expected an array, got an object");
}

}  // namespace
}  // namespace skinview::model

namespace skinview::model {
namespace {

// Every truncation and a spread of single-byte changes of a valid file load or
// fail with a message naming the source; none throws or crashes (run under
// the sanitizer build too).
TEST(NativeLoadErrorFile, TruncationsAndByteChangesNeverCrash) {
  Result<std::string> text = formatNativeModel(skinview::testing::makeSmallModel());
  ASSERT_TRUE(text) << text.error();
  size_t failures = 0;
  auto check = [&](const std::string& mutated) {
    Result<scene::SkinnedModel> r = parseNativeModel(mutated, "mutant.skv.json");
    if (!r) {
      ++failures;
      EXPECT_EQ(r.error().rfind("mutant.skv.json: ", 0), 0u) << r.error();
    }
  };
  for (size_t n = 0; n < text->size(); ++n) check(text->substr(0, n));
  const char replacements[] = {'\0', '"', '[', '}', '-', '9', 'e', ',', '\xff'};
  uint32_t state = 12345;  // a fixed LCG: the same cases every run
  for (int i = 0; i < 3000; ++i) {
    state = state * 1664525u + 1013904223u;
    std::string mutated = *text;
    mutated[(state >> 8) % mutated.size()] = replacements[(state >> 24) % sizeof(replacements)];
    check(mutated);
  }
  EXPECT_GT(failures, text->size());  // the truncations at least
}

}  // namespace
}  // namespace skinview::model
