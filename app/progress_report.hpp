#pragma once
// Progress of a render that writes several frames: a redrawn bar on a
// terminal, one line per frame otherwise (logs, pipes), nothing for a still.
// The formatting functions are pure so that they can be checked in isolation.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "app/frame_plan.hpp"
#include "engine/util/result.hpp"

namespace skinview::app {

enum class ProgressMode {
  Bar,    // one line on stderr, redrawn at most ~10 times a second, cleared by finish()
  Lines,  // "frame 12 (t=0.400 s) -> out/f0012.png" on stdout for every frame
  None,
};

// --progress bar|lines|none (any case; also from SKINVIEW_PROGRESS).
Result<ProgressMode> parseProgressMode(const std::string& text);

// The mode asked for, when there is one; otherwise None for a single frame,
// Bar when stderr is a terminal, else Lines.
ProgressMode chooseProgressMode(uint32_t totalFrames, std::optional<ProgressMode> requested);

// "[#######.......] 12/48  3.1 frames/s  eta 11 s" (`barWidth` cells between
// the brackets; rate and eta "--" before the first frame).
std::string formatProgressBar(uint32_t done, uint32_t total, double elapsedSeconds, uint32_t barWidth = 20);
// "frame 12 (t=0.400 s) -> out/f0012.png"; the requested time when it was
// clamped: "frame 90 (t=3.000 s, shown at 2.000 s) -> ...".
std::string formatFrameLine(const PlannedFrame& frame, const std::string& path);
// "rendered 48 frames in 15.2 s (3.16 frames/s)"; "1 frame" for one.
std::string formatSummary(uint32_t frames, double seconds);
// "11 s", "2 min 05 s", "1 h 02 min".
std::string formatDuration(double seconds);

// Construct it just before the render loop (Bar mode draws "0/N" at once and
// owns the terminal line until finish()); the clock starts there.
class ProgressReport {
 public:
  ProgressReport(uint32_t total, ProgressMode mode);
  ProgressReport(const ProgressReport&) = delete;
  ProgressReport& operator=(const ProgressReport&) = delete;
  ~ProgressReport();  // finish() if not done yet, so the bar never stays on the terminal

  // After frame `frame` was written to `path`.
  void frameDone(const PlannedFrame& frame, const std::string& path);
  // Clears the bar (Bar mode); idempotent. Call before printing anything else.
  void finish();
  // formatSummary of the frames done so far and the time since construction.
  std::string summary() const;

 private:
  double elapsedSeconds() const;
  void drawBar();

  uint32_t total_;
  ProgressMode mode_;
  uint32_t done_ = 0;
  bool barShown_ = false;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point lastDraw_{};
};

}  // namespace skinview::app
