// fuzz_seed_models DIR: writes small native-format models (.skv.json) into
// DIR, seeds for the native_model target. Generated at run time by
// scripts/fuzz rather than committed, so they follow the format as it evolves.
// The shipped asset (assets/arm.skv.json, 700 KiB) is too large a seed: every
// mutation of it would cost milliseconds.
#include <cstdio>
#include <filesystem>
#include <string>

#include "engine/model/native_format.hpp"
#include "engine/scene/chain_rig.hpp"
#include "tests/model/test_models.hpp"

namespace {

bool writeSeed(const std::filesystem::path& dir, const std::string& name, const skinview::scene::SkinnedModel& model) {
  const std::filesystem::path path = dir / (name + ".skv.json");
  if (skinview::Result<void> saved = skinview::model::saveNativeModel(model, path); !saved) {
    std::fprintf(stderr, "fuzz_seed_models: %s\n", saved.error().c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_seed_models DIR\n");
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    std::fprintf(stderr, "fuzz_seed_models: %s: %s\n", dir.string().c_str(), ec.message().c_str());
    return 1;
  }
  bool ok = writeSeed(dir, "three_bone_chain", skinview::testing::makeSmallModel());
  ok = writeSeed(dir, "chain_rig_3", skinview::scene::makeChainRig(3, 1, 3)) && ok;
  return ok ? 0 : 1;
}
