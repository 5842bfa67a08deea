// --json on info, devices, render and compare (docs/json.md): every report
// parses, says its schema, and holds the figures the text report prints,
// for passing and failing work alike.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/cli_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runSkinview;
using skinview::testing::sharedModel;

namespace {

const std::string kCharacter = SKINVIEW_SOURCE_DIR "/tests/data/character/character-draco.glb";

nlohmann::json parsed(const ProcessResult& r, const std::string& schema) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(r.out);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not JSON: " << e.what() << "\n" << r.out;
    return nlohmann::json::object();
  }
  EXPECT_EQ(j.value("schema", ""), schema);
  EXPECT_TRUE(j.contains("skinview"));
  return j;
}

}  // namespace

TEST(JsonCli, InfoTellsWhatTheModelHolds) {
  const ProcessResult r = runSkinview({"info", kCharacter, "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = parsed(r, "skinview.info/1");
  EXPECT_EQ(j["bones"].size(), 15u);
  EXPECT_EQ(j["bones"][0]["name"], "hips");
  EXPECT_TRUE(j["bones"][0]["parent"].is_null());
  EXPECT_EQ(j["mesh"]["vertices"], 1416);
  EXPECT_EQ(j["mesh"]["influencesPerVertex"]["2"], 296);
  ASSERT_EQ(j["morphSets"].size(), 1u);
  EXPECT_EQ(j["morphSets"][0]["targets"][1]["name"], "nose");
  EXPECT_EQ(j["animations"][0]["name"], "walk");
  EXPECT_EQ(j["animations"][0]["keys"]["morphWeights"], 9);
  bool hair = false;
  for (const auto& m : j["materials"]) {
    if (m["name"] == "hair") {
      hair = true;
      EXPECT_EQ(m["alphaMode"], "MASK");
      EXPECT_EQ(m["doubleSided"], true);
      EXPECT_EQ(m["baseColorTexture"]["width"], 64);
    }
  }
  EXPECT_TRUE(hair);
  const ProcessResult fit = runSkinview({"info", "builtin:chain64", "--constants", "96", "--json"});
  ASSERT_EQ(fit.exitCode, 0) << fit.err;
  EXPECT_EQ(parsed(fit, "skinview.info/1")["shader"]["batches"], 3);
}

TEST(JsonCli, DevicesMarksTheOneSkinviewUses) {
  const ProcessResult r = runSkinview({"devices", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = parsed(r, "skinview.devices/1");
  ASSERT_FALSE(j["devices"].empty());
  size_t chosen = 0;
  for (const auto& d : j["devices"]) chosen += d["chosen"].get<bool>() ? 1u : 0u;
  EXPECT_EQ(chosen, 1u);
  EXPECT_TRUE(j["chosen"].is_number());
}

TEST(JsonCli, RenderSummariesOfAStillASequenceAndAVideo) {
  const std::string dir = freshOutputDir("json-render");
  const ProcessResult still = runSkinview({"render", "--size", "64x48", "--json", "--out", dir + "/still.png"});
  ASSERT_EQ(still.exitCode, 0) << still.err;
  const nlohmann::json s = parsed(still, "skinview.render/1");
  EXPECT_EQ(s["kind"], "still");
  EXPECT_EQ(s["outputs"][0], dir + "/still.png");
  EXPECT_TRUE(std::filesystem::exists(dir + "/still.png"));
  EXPECT_EQ(s["width"], 64);
  EXPECT_GT(s["renderMs"].get<double>(), 0.0);
  const ProcessResult seq = runSkinview({"render", "--size", "64x48", "--frames", "0:3", "--json", "--out", dir + "/f/{frame}.png"});
  ASSERT_EQ(seq.exitCode, 0) << seq.err;
  const nlohmann::json q = parsed(seq, "skinview.render/1");
  EXPECT_EQ(q["kind"], "sequence");
  EXPECT_EQ(q["frames"], 4);
  EXPECT_EQ(q["outputs"].size(), 4u);
  EXPECT_EQ(q["fps"], 30.0);
  EXPECT_GT(q["framesPerSecond"].get<double>(), 0.0);
  const ProcessResult video = runSkinview({"render", "--size", "64x48", "--frames", "0:5", "--json", "--out", dir + "/v.webm"});
  ASSERT_EQ(video.exitCode, 0) << video.err;
  const nlohmann::json v = parsed(video, "skinview.render/1");
  EXPECT_EQ(v["format"], "VP9 in WebM");
  EXPECT_EQ(v["frames"], 6);
  EXPECT_EQ(v["outputs"].size(), 1u);
}

TEST(JsonCli, CompareReportsEveryFrameAndTheVerdict) {
  const ProcessResult r = runSkinview({"compare", kCharacter, "--frames", "0:4", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json j = parsed(r, "skinview.compare/1");
  EXPECT_EQ(j["summary"]["pass"], true);
  EXPECT_EQ(j["summary"]["frames"], 5);
  EXPECT_EQ(j["summary"]["framesPassed"], 5);
  ASSERT_EQ(j["frames"].size(), 5u);
  for (const auto& f : j["frames"]) {
    EXPECT_EQ(f["pass"], true);
    EXPECT_LE(f["positions"]["max"].get<double>(), f["positions"]["tolerance"].get<double>());
    EXPECT_EQ(f["picture"]["unmatchedOffEdges"], 0);
  }
  EXPECT_EQ(j["morphTargets"], 2);
  // A broken shader (two weights swapped): exit 1, the failing check named
  // per frame with its sentence, and counted in the summary.
  const std::string dir = freshOutputDir("json-compare-broken");
  std::ifstream in(SKINVIEW_SOURCE_DIR "/shaders/skin/skin4_dx9.vsh");
  std::stringstream text;
  text << in.rdbuf();
  std::string broken = text.str();
  broken.replace(broken.find("mul r4.xyz, r2.xyz, v1.xxx"), 26, "mul r4.xyz, r2.xyz, v1.yyy");
  std::ofstream(dir + "/broken.vsh") << broken;
  const ProcessResult bad = runSkinview({"compare", sharedModel("CesiumMan/CesiumMan.gltf"), "--shader", dir + "/broken.vsh",
                                         "--frames", "0:1", "--no-images", "--json"});
  EXPECT_EQ(bad.exitCode, 1) << bad.err;
  const nlohmann::json b = parsed(bad, "skinview.compare/1");
  EXPECT_EQ(b["summary"]["pass"], false);
  EXPECT_EQ(b["summary"]["failedChecks"]["positions"], 2);
  EXPECT_EQ(b["frames"][0]["failed"][0], "positions");
  EXPECT_CONTAINS(b["frames"][0]["failures"][0].get<std::string>(), "positions: vertex ");
  EXPECT_TRUE(b["frames"][0]["picture"].is_null());
}
