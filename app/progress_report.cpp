#include "app/progress_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include <fmt/core.h>

namespace skinview::app {
namespace {

constexpr auto kRedrawInterval = std::chrono::milliseconds(100);  // ~10 redraws a second

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c;
  return out;
}

// Frames per second with about three significant digits, never in exponent form.
std::string formatRate(double rate) {
  if (rate >= 100.0) return fmt::format("{:.0f}", rate);
  if (rate >= 10.0) return fmt::format("{:.1f}", rate);
  return fmt::format("{:.2f}", rate);
}

}  // namespace

Result<ProgressMode> parseProgressMode(const std::string& text) {
  const std::string v = lower(text);
  if (v == "bar") return ProgressMode::Bar;
  if (v == "lines") return ProgressMode::Lines;
  if (v == "none") return ProgressMode::None;
  return makeError("--progress '" + text + "' is not bar, lines or none (SKINVIEW_PROGRESS takes the same)");
}

ProgressMode chooseProgressMode(uint32_t totalFrames, std::optional<ProgressMode> requested) {
  if (requested) return *requested;
  if (totalFrames <= 1) return ProgressMode::None;
  return isatty(STDERR_FILENO) ? ProgressMode::Bar : ProgressMode::Lines;
}

std::string formatDuration(double seconds) {
  const long s = std::lround(std::max(0.0, seconds));
  if (s < 60) return fmt::format("{} s", s);
  if (s < 3600) return fmt::format("{} min {:02} s", s / 60, s % 60);
  return fmt::format("{} h {:02} min", s / 3600, (s % 3600) / 60);
}

std::string formatProgressBar(uint32_t done, uint32_t total, double elapsedSeconds, uint32_t barWidth) {
  done = std::min(done, total);
  const uint32_t filled = total == 0 ? barWidth : static_cast<uint32_t>(uint64_t{done} * barWidth / total);
  std::string bar = "[" + std::string(filled, '#') + std::string(barWidth - filled, '.') + "]";
  bar += fmt::format(" {}/{}", done, total);
  if (done == 0 || !(elapsedSeconds > 0.0)) return bar + "  -- frames/s  eta --";
  const double rate = done / elapsedSeconds;
  // One decimal: the redrawn figure should not flicker in its last digits.
  const std::string shownRate = rate >= 100.0 ? fmt::format("{:.0f}", rate) : fmt::format("{:.1f}", rate);
  return bar + fmt::format("  {} frames/s  eta {}", shownRate, formatDuration((total - done) / rate));
}

std::string formatFrameLine(const PlannedFrame& frame, const std::string& path) {
  std::string time = fmt::format("t={:.3f} s", static_cast<double>(frame.requestedSeconds));
  if (frame.seconds != frame.requestedSeconds) time += fmt::format(", shown at {:.3f} s", static_cast<double>(frame.seconds));
  return fmt::format("frame {} ({}) -> {}", frame.number, time, path);
}

std::string formatSummary(uint32_t frames, double seconds) {
  const double rate = seconds > 0.0 ? frames / seconds : 0.0;
  return fmt::format("rendered {} frame{} in {:.1f} s ({} frames/s)", frames, frames == 1 ? "" : "s", seconds,
                     formatRate(rate));
}

ProgressReport::ProgressReport(uint32_t total, ProgressMode mode) : total_(total), mode_(mode) {
  if (mode_ == ProgressMode::Bar) drawBar();  // "0/N": the first frame may take a while
}

ProgressReport::~ProgressReport() { finish(); }

double ProgressReport::elapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressReport::drawBar() {
  // \r then erase to the end of the line: a shorter redraw leaves no tail.
  fmt::print(stderr, "\r{}\033[K", formatProgressBar(done_, total_, elapsedSeconds()));
  std::fflush(stderr);
  barShown_ = true;
  lastDraw_ = std::chrono::steady_clock::now();
}

void ProgressReport::frameDone(const PlannedFrame& frame, const std::string& path) {
  ++done_;
  switch (mode_) {
    case ProgressMode::Lines:
      fmt::print("{}\n", formatFrameLine(frame, path));
      std::fflush(stdout);  // one line per frame even through a pipe
      break;
    case ProgressMode::Bar:
      if (done_ == total_ || std::chrono::steady_clock::now() - lastDraw_ >= kRedrawInterval) drawBar();
      break;
    case ProgressMode::None:
      break;
  }
}

void ProgressReport::finish() {
  if (finished_) return;
  finished_ = true;
  if (barShown_) {
    fmt::print(stderr, "\r\033[K");
    std::fflush(stderr);
  }
}

std::string ProgressReport::summary() const { return formatSummary(done_, elapsedSeconds()); }

}  // namespace skinview::app
