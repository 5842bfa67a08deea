#pragma once
// The native model format: a SkinnedModel as JSON text ("format":
// "skinview-model", "version": 1), documented field by field in
// docs/native-format.md. The file holds exactly what a skinned model needs:
// vertices (position, normal, texture coordinate, up to four bone influences),
// triangles, bones (name, parent, length, offset or translation, rotation) and
// animations (per-bone keys of time, rotation, translation).
//
// Loading never throws and never crashes on bad input: every failure is a
// Result error whose message starts with the source name (the file path) and
// names the JSON path at fault, e.g. "arm.skv.json: bones[3].parent: ...".
// After parsing, scene::buildSkinnedRuntime validates the model once more, so
// skeleton and animation rules live in one place.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/anim/animation.hpp"
#include "engine/anim/skeleton.hpp"
#include "engine/scene/skinned_model.hpp"
#include "engine/util/result.hpp"

namespace skinview::model {

inline constexpr std::string_view kNativeFormatName = "skinview-model";
inline constexpr int64_t kNativeFormatVersion = 1;
// The file name ending the model loader dispatch recognises (model_loader.hpp).
inline constexpr std::string_view kNativeExtension = ".skv.json";

// Size bounds, checked before the data is used. A JSON document in memory takes
// several times its file size, so the file cap also bounds memory.
struct NativeLimits {
  uint64_t maxFileBytes = 256ull << 20;  // 256 MiB
  uint32_t maxVertices = 1u << 22;       // 4,194,304
  uint32_t maxTriangles = 1u << 23;      // 8,388,608
  uint32_t maxBones = anim::kMaxBones;   // 1024
  uint32_t maxAnimations = 1024;
  uint32_t maxTracksPerAnimation = anim::kMaxBones;     // at most one track per bone
  uint32_t maxKeysPerTrack = anim::kMaxKeysPerChannel;  // 1,048,576
  uint32_t maxNameBytes = 1024;                         // model, bone and animation names
  uint32_t maxJsonDepth = 32;  // nesting of arrays and objects (the format needs 5): "[[[[..." costs ~50 bytes a level
};

// Parses native-format text. `sourceName` (usually the file path) starts every
// error message. The result has passed scene::buildSkinnedRuntime.
Result<scene::SkinnedModel> parseNativeModel(std::string_view text, std::string_view sourceName,
                                             const NativeLimits& limits = {});

// Reads and parses a native-format file: a missing or unreadable file, a file
// over limits.maxFileBytes, and every parse error are reported with the path.
Result<scene::SkinnedModel> loadNativeModel(const std::filesystem::path& path, const NativeLimits& limits = {});

// The native-format text of `model`, deterministic (the same model gives the
// same bytes) and exact: parsing it gives back a model equal to `model` in
// every float bit (negative zero included). Fails, naming the element, when
// the model holds what the format cannot: a bind scale other than 1, imported
// inverse bind matrices, an imported palette, materials, vertex colours, scale keys, cubic-spline keys, rotation and
// translation keys of one track at different times or with different
// interpolation, non-finite numbers, names that are not UTF-8.
Result<std::string> formatNativeModel(const scene::SkinnedModel& model);

// formatNativeModel written to `path` (missing folders are not created). The
// message names the path.
Result<void> saveNativeModel(const scene::SkinnedModel& model, const std::filesystem::path& path);

}  // namespace skinview::model
