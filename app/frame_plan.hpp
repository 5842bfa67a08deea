#pragma once
// Which frames a render writes: stills, sequences, turntables, contact sheets
// and shards of a sequence, planned from the command line's request before
// any Vulkan work. Pure: no GPU, no files. Every error and warning names the
// option it is about ("--frames", "--duration", "--shard", ...).
//
// Terms:
//   frame number  the n of a frame at --fps: it is shown at n / fps seconds
//                 and names the output file through {frame}.
//   sequence      the ordered list of every frame of the request (all shards);
//                 a frame's index is its position in it, from 0.
//   still         a request for one frame (no range, no turntable, no sheet).
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/util/result.hpp"

namespace skinview::app {

// The default still: this fraction of the animation's duration (1.2 s of the
// arm's 4 s flex and relax, on its way up), or 0 s for the bind pose or an
// animation without length.
inline constexpr float kDefaultStillFraction = 0.3f;
float defaultStillSeconds(std::optional<float> animationDuration);

inline constexpr uint32_t kMaxSequenceFrames = 100000;
inline constexpr float kMinFps = 0.001f;  // one frame in about 17 minutes
inline constexpr float kMaxFps = 1000.0f;
inline constexpr uint32_t kMaxContactSheetCellsPerSide = 64;  // columns and rows, each

struct FrameRequest {
  std::optional<float> time;                             // --time T: a still (or a turntable) at T seconds
  std::optional<std::pair<uint32_t, uint32_t>> frames;   // --frames A:B: frame numbers A..B, both included
  std::optional<float> duration;                         // --duration D: frames 0..round(D*fps)-1, a loop of D s
  float fps = 30.0f;                                     // --fps, in [kMinFps, kMaxFps]
  std::optional<uint32_t> turntable;                     // --turntable N: the camera orbits once every N frames
  std::optional<std::pair<uint32_t, uint32_t>> contactSheet;  // --contact-sheet COLSxROWS
  std::optional<std::pair<uint32_t, uint32_t>> shard;         // --shard K/N: the K-th of N blocks, 1 <= K <= N
  // With no --time, --frames, --duration, --turntable or --contact-sheet:
  // false, a still at defaultStillSeconds; true, every frame of the animation
  // (render sets it when --out contains {frame}; compare always does).
  bool wholeAnimationByDefault = false;
  std::optional<float> animationDuration;  // seconds; empty: the bind pose (no animation)
  std::string animationName;               // for messages
};

struct PlannedFrame {
  uint32_t index = 0;        // position in the whole sequence (the contact-sheet cell for a sheet)
  uint32_t number = 0;       // frame number, for {frame} and messages
  float seconds = 0.0f;      // the time to pose, clamped to the animation's end
  float requestedSeconds = 0.0f;  // before clamping (equal unless past the end)
  float azimuthOffsetDegrees = 0.0f;  // added to the camera's azimuth: 360 * index / N for --turntable N, in [0, 360)
};

enum class PlanKind {
  Still,         // one frame, one file
  Sequence,      // more than one frame, one file per frame: --out needs {frame}
  ContactSheet,  // cols * rows frames composed into one file
};

struct FramePlan {
  PlanKind kind = PlanKind::Still;
  std::vector<PlannedFrame> frames;  // this shard's frames, in sequence order (all of them without --shard)
  uint32_t totalFrames = 0;          // of the whole sequence, every shard together
  uint32_t firstIndexInSequence = 0; // index of frames[0] (of where it would be when this shard is empty)
  uint32_t largestFrameNumber = 0;   // over the whole sequence: fixes the {frame} width for every shard
  uint32_t sheetColumns = 0, sheetRows = 0;  // for ContactSheet
  // Empty shard (--shard K/N with N > frames): nothing to render, not an error.
  bool emptyShard() const { return frames.empty(); }
  std::vector<std::string> warnings;  // at most one: times past the animation's end (already clamped)
};

// Rules (each violation is an error naming the options):
//  - --time excludes --frames and --duration; --frames and --duration exclude
//    each other. Times must be finite and >= 0; --fps in [0.001, 1000].
//  - No range: a still at --time or the default time; --turntable N makes it
//    N frames (numbers 0..N-1) at that time, orbiting; a contact sheet, or
//    wholeAnimationByDefault, takes the whole animation: frames
//    0..floor(duration * fps + 1e-4), ends included.
//  - --turntable N with a range: the i-th frame of the sequence is offset by
//    360 * (i mod N) / N degrees.
//  - A sequence has at most kMaxSequenceFrames frames.
//  - --contact-sheet COLSxROWS (1..64 each): COLS*ROWS cells spread evenly
//    over the range (or the turntable), first and last included; cell times
//    and azimuths are interpolated, so they need not fall on whole frames
//    (the number is the nearest frame's). Over the whole animation the last
//    cell is the animation's end. Not with --shard, not with a lone --time.
//  - --shard K/N: sequence indices [floor((K-1)*T/N), floor(K*T/N)).
//  - Times past the animation's end are clamped to it, with one warning that
//    names the animation, its duration and the frames affected.
Result<FramePlan> planFrames(const FrameRequest& request);

// Width of {frame} for the plan: max(4, digits of largestFrameNumber), the
// same for every shard.
uint32_t frameNumberDigits(const FramePlan& plan);

// True when `pattern` contains "{frame}" or "{frame:" (valid or not).
bool hasFramePlaceholder(const std::string& pattern);

// `pattern` (the --out path) with every {frame} replaced by `number`
// zero-padded to `digits`, and every {frame:W} (W = 1..9) zero-padded to W;
// longer numbers are never cut. Other braces are literal. Errors name the
// pattern: "{frame" not followed by "}" or ":W}".
Result<std::string> frameFileName(const std::string& pattern, uint32_t number, uint32_t digits);

// The pattern is well formed, and has {frame} when `sequence` (more than one
// file is written); the error gives an example (--out frames/arm_{frame}.png).
Result<void> checkFramePattern(const std::string& pattern, bool sequence);

// Option texts. Each error names the option and the accepted form.
Result<std::pair<uint32_t, uint32_t>> parseFrameRange(const std::string& text);   // --frames "A:B", A <= B
Result<std::pair<uint32_t, uint32_t>> parseContactSheet(const std::string& text);  // "COLSxROWS", 1..64 each
Result<std::pair<uint32_t, uint32_t>> parseShard(const std::string& text);         // "K/N", 1 <= K <= N

// --shard: a block K/N of the sequence, or "auto": the batch scheduler's
// variables say which (shardFromScheduler).
struct ShardOption {
  bool fromScheduler = false;
  std::pair<uint32_t, uint32_t> fixed{1, 1};  // K/N when not fromScheduler
};
Result<ShardOption> parseShardOption(const std::string& text);

// The environment, one variable at a time (nullopt: not set). Tests pass
// their own.
using EnvironmentLookup = std::function<std::optional<std::string>(const char* name)>;

// --shard auto: K/N from the first scheduler whose variables are set, in
// this order (docs/render-command.md, "Batch schedulers"):
//  - a Slurm job array: SLURM_ARRAY_TASK_ID, with SLURM_ARRAY_TASK_MIN, and
//    SLURM_ARRAY_TASK_COUNT (else MAX and STEP: (MAX - MIN) / STEP + 1
//    tasks); K = (ID - MIN) / STEP + 1. `shardCount`, when given, must agree;
//  - a Kubernetes Indexed Job: JOB_COMPLETION_INDEX (from 0), N from
//    `shardCount` (the job's completions), which is then required;
//  - GNU parallel: PARALLEL_SEQ (from 1), N from `shardCount`, required.
// Errors name the variable and its value, or the option; none set is an
// error that says what to run it under.
Result<std::pair<uint32_t, uint32_t>> shardFromScheduler(const EnvironmentLookup& environment,
                                                         std::optional<uint32_t> shardCount);

}  // namespace skinview::app
