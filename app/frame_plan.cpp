#include "app/frame_plan.hpp"

#include <system_error>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>

#include <fmt/format.h>

namespace skinview::app {
namespace {

// Frame numbers stay below this so that {frame} has at most 9 digits and
// number / fps stays exact enough in float.
constexpr double kMaxFrameNumber = 999999999.0;
// A frame is past the end only beyond this fraction of a frame: the whole
// animation's last frame floor(d * fps + 1e-4) may overshoot d by that much.
constexpr double kEndToleranceFrames = 1e-4;

std::string seconds(double s) { return fmt::format("{:.4g}", s); }

// The sequence before shards and contact sheets: `count` frames, either a
// range of frame numbers from `firstNumber` at fps, or (`fixedSeconds`) a
// turntable at one moment, numbered 0..count-1.
struct Range {
  uint32_t count = 1;
  uint32_t firstNumber = 0;
  std::optional<float> fixedSeconds;
  bool wholeAnimation = false;
  std::string option;  // what chose it, for messages: "--frames 0:90", "--time 5", ...
};

bool parseNumber(std::string_view text, uint32_t& out) {
  if (text.empty() || text.size() > 9 || text.find_first_not_of("0123456789") != std::string_view::npos) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

// "A<sep>B" as two numbers of at most 9 digits.
bool parsePair(const std::string& text, std::string_view separators, std::pair<uint32_t, uint32_t>& out) {
  const size_t at = text.find_first_of(separators);
  return at != std::string::npos && parseNumber(std::string_view(text).substr(0, at), out.first) &&
         parseNumber(std::string_view(text).substr(at + 1), out.second);
}

Result<void> checkTime(const char* option, float value) {
  if (!std::isfinite(value)) return makeError(fmt::format("{} {} is not finite", option, value));
  if (value < 0.0f) return makeError(fmt::format("{} {} is negative (times start at 0 s)", option, value));
  return {};
}

Result<void> checkExclusions(const FrameRequest& r) {
  if (r.time && r.frames) {
    return makeError("--time and --frames exclude each other: --time is one moment, --frames a range; give one");
  }
  if (r.time && r.duration) {
    return makeError("--time and --duration exclude each other: --time is one moment, --duration a range; give one");
  }
  if (r.frames && r.duration) {
    return makeError("--frames and --duration exclude each other: both choose the range; give one");
  }
  if (r.contactSheet && r.shard) {
    return makeError("--contact-sheet and --shard exclude each other: a contact sheet is one image made in one run");
  }
  if (r.contactSheet && r.time && !r.turntable) {
    return makeError(fmt::format(
        "--contact-sheet needs several frames but --time {} is one moment: give --frames or --duration (or neither: "
        "the whole animation), or add --turntable N to orbit around that moment",
        *r.time));
  }
  return {};
}

// A frame number from seconds * fps, saturated: times come from files (an
// animation's duration) and must not overflow the conversion.
uint32_t frameNumberOf(double frames) {
  if (!(frames > 0.0)) return 0;
  return frames >= 4294967295.0 ? UINT32_MAX : static_cast<uint32_t>(std::lround(frames));
}

Result<void> checkValues(const FrameRequest& r) {
  if (!std::isfinite(r.fps) || !(r.fps >= kMinFps) || r.fps > kMaxFps) {
    return makeError(fmt::format("--fps {} is out of range: frames per second must be from {} to {}", r.fps, kMinFps,
                                 kMaxFps));
  }
  if (r.time) {
    if (Result<void> ok = checkTime("--time", *r.time); !ok) return ok;
    if (static_cast<double>(*r.time) * static_cast<double>(r.fps) > kMaxFrameNumber) {
      return makeError(fmt::format("--time {} is too large: at most frame {} at {} frames/s", *r.time,
                                   kMaxFrameNumber, r.fps));
    }
  }
  if (r.duration) {
    if (!std::isfinite(*r.duration)) return makeError(fmt::format("--duration {} is not finite", *r.duration));
    if (!(*r.duration > 0.0f)) return makeError(fmt::format("--duration {} must be above 0 s", *r.duration));
  }
  if (r.frames && r.frames->first > r.frames->second) {
    return makeError(fmt::format("--frames {}:{}: FIRST must not be after LAST", r.frames->first, r.frames->second));
  }
  if (r.turntable && (*r.turntable < 1 || *r.turntable > kMaxSequenceFrames)) {
    return makeError(fmt::format("--turntable {} is out of range: the frames of one orbit, from 1 to {}",
                                 *r.turntable, kMaxSequenceFrames));
  }
  if (r.contactSheet) {
    const auto [cols, rows] = *r.contactSheet;
    if (cols < 1 || rows < 1 || cols > kMaxContactSheetCellsPerSide || rows > kMaxContactSheetCellsPerSide) {
      return makeError(fmt::format("--contact-sheet {}x{} is out of range: columns and rows from 1 to {}", cols,
                                   rows, kMaxContactSheetCellsPerSide));
    }
  }
  if (r.shard && (r.shard->first < 1 || r.shard->first > r.shard->second)) {
    return makeError(fmt::format("--shard {}/{} is out of range: K/N needs 1 <= K <= N", r.shard->first,
                                 r.shard->second));
  }
  if (r.animationDuration && !(std::isfinite(*r.animationDuration) && *r.animationDuration >= 0.0f)) {
    return makeError(fmt::format("animation '{}' has an invalid duration {}", r.animationName, *r.animationDuration));
  }
  return {};
}

Result<void> checkCount(uint64_t count, const std::string& what) {
  if (count > kMaxSequenceFrames) {
    return makeError(fmt::format("{} is {} frames: at most {} in a sequence", what, count, kMaxSequenceFrames));
  }
  return {};
}

Result<Range> chooseRange(const FrameRequest& r) {
  Range range;
  const double fps = r.fps;
  if (r.frames) {
    range.option = fmt::format("--frames {}:{}", r.frames->first, r.frames->second);
    const uint64_t count = uint64_t{r.frames->second} - r.frames->first + 1;
    if (Result<void> ok = checkCount(count, range.option); !ok) return ok.failure();
    range.firstNumber = r.frames->first;
    range.count = static_cast<uint32_t>(count);
  } else if (r.duration) {
    range.option = fmt::format("--duration {}", *r.duration);
    const double count = std::round(static_cast<double>(*r.duration) * fps);
    if (count < 1.0) {
      return makeError(fmt::format("{} is shorter than half a frame at {} frames/s: no frames (1 frame is {} s)",
                                   range.option, r.fps, seconds(1.0 / fps)));
    }
    if (Result<void> ok = checkCount(static_cast<uint64_t>(std::min(count, 1e12)),
                                     fmt::format("{} at {} frames/s", range.option, r.fps));
        !ok) {
      return ok.failure();
    }
    range.count = static_cast<uint32_t>(count);
  } else if (r.turntable) {
    const float at = r.time ? *r.time : defaultStillSeconds(r.animationDuration);
    range.option = r.time ? fmt::format("--time {}", *r.time) : fmt::format("--turntable {}", *r.turntable);
    range.fixedSeconds = at;
    range.count = *r.turntable;
  } else if (r.time || !(r.contactSheet || r.wholeAnimationByDefault)) {
    const float at = r.time ? *r.time : defaultStillSeconds(r.animationDuration);
    range.option = r.time ? fmt::format("--time {}", *r.time) : std::string("the default time");
    range.fixedSeconds = at;
    range.firstNumber = frameNumberOf(static_cast<double>(at) * fps);
  } else {
    const double duration = r.animationDuration.value_or(0.0f);
    const double last = std::floor(duration * fps + kEndToleranceFrames);
    const std::string what =
        r.animationDuration ? fmt::format("the whole animation '{}' ({} s) at {} frames/s", r.animationName,
                                          seconds(duration), r.fps)
                            : std::string("the bind pose");
    if (last + 1.0 > kMaxSequenceFrames) {
      return makeError(fmt::format("{} is {:.0f} frames: at most {} in a sequence; choose a range with --frames or "
                                   "--duration, or a lower --fps",
                                   what, last + 1.0, kMaxSequenceFrames));
    }
    range.option = what;
    range.count = static_cast<uint32_t>(last) + 1;
    range.wholeAnimation = true;
  }
  return range;
}

float clampToAnimation(float t, const FrameRequest& r) {
  return r.animationDuration ? std::min(t, *r.animationDuration) : t;
}

// The frame at (possibly fractional) sequence position `q`.
PlannedFrame frameAt(const Range& range, double q, const FrameRequest& r) {
  PlannedFrame f;
  if (range.fixedSeconds) {
    f.requestedSeconds = *range.fixedSeconds;
    f.number = r.turntable ? static_cast<uint32_t>(std::lround(q)) : range.firstNumber;
  } else {
    const double number = range.firstNumber + q;
    f.requestedSeconds = static_cast<float>(number / static_cast<double>(r.fps));
    f.number = static_cast<uint32_t>(std::lround(number));
  }
  f.seconds = clampToAnimation(f.requestedSeconds, r);
  if (r.turntable) {
    const double n = *r.turntable;
    f.azimuthOffsetDegrees = static_cast<float>(360.0 * std::fmod(q, n) / n);
    if (f.azimuthOffsetDegrees >= 360.0f) f.azimuthOffsetDegrees = 0.0f;  // float rounding of 360 * (n - tiny) / n
  }
  return f;
}

bool pastEnd(const PlannedFrame& f, const FrameRequest& r) {
  const double fps = r.fps;
  return r.animationDuration && static_cast<double>(f.requestedSeconds) * fps >
                                    static_cast<double>(*r.animationDuration) * fps + kEndToleranceFrames;
}

// One warning for the frames of `plan` past the end (a contiguous tail: times
// never decrease along a plan).
std::optional<std::string> pastEndWarning(const FramePlan& plan, const Range& range, const FrameRequest& r) {
  const auto first = std::find_if(plan.frames.begin(), plan.frames.end(), [&](const auto& f) { return pastEnd(f, r); });
  if (first == plan.frames.end()) return std::nullopt;
  const PlannedFrame& last = plan.frames.back();
  const std::string end =
      fmt::format("past the end of '{}' ({} s): the last pose is shown", r.animationName, seconds(*r.animationDuration));
  if (range.fixedSeconds) return fmt::format("{} is {}", range.option, end);
  const std::string times = first->requestedSeconds == last.requestedSeconds
                                ? seconds(first->requestedSeconds)
                                : seconds(first->requestedSeconds) + ".." + seconds(last.requestedSeconds);
  if (plan.kind == PlanKind::ContactSheet) {
    const uint32_t cells = static_cast<uint32_t>(plan.frames.size());
    if (first->index + 1 == cells) return fmt::format("{}: cell {} of {} ({} s) is {}", range.option, cells, cells, times, end);
    return fmt::format("{}: cells {}..{} of {} ({} s) are {}", range.option, first->index + 1, cells, cells, times, end);
  }
  if (first->number == last.number) return fmt::format("{}: frame {} ({} s) is {}", range.option, last.number, times, end);
  return fmt::format("{}: frames {}..{} ({} s) are {}", range.option, first->number, last.number, times, end);
}

Result<FramePlan> planContactSheet(const Range& range, const FrameRequest& r) {
  const auto [cols, rows] = *r.contactSheet;
  const uint32_t cells = cols * rows;
  if (range.count == 1 && cells > 1) {
    return makeError(fmt::format(
        "--contact-sheet {}x{} spreads {} cells over a range, but {} is a single frame: give a longer --frames or "
        "--duration range, or --turntable N",
        cols, rows, cells, range.option));
  }
  FramePlan plan;
  plan.kind = PlanKind::ContactSheet;
  plan.sheetColumns = cols;
  plan.sheetRows = rows;
  plan.totalFrames = cells;
  const double span = range.count - 1.0;
  for (uint32_t i = 0; i < cells; ++i) {
    const double q = cells == 1 ? 0.0 : span * i / (cells - 1.0);
    PlannedFrame f = frameAt(range, q, r);
    if (range.wholeAnimation && r.animationDuration && cells > 1) {
      // Over the whole animation, the last cell is its very end.
      f.requestedSeconds = static_cast<float>(static_cast<double>(*r.animationDuration) * i / (cells - 1.0));
      f.seconds = clampToAnimation(f.requestedSeconds, r);
      f.number = frameNumberOf(static_cast<double>(f.requestedSeconds) * static_cast<double>(r.fps));
    }
    f.index = i;
    plan.largestFrameNumber = std::max(plan.largestFrameNumber, f.number);
    plan.frames.push_back(f);
  }
  return plan;
}

}  // namespace

float defaultStillSeconds(std::optional<float> animationDuration) {
  return animationDuration ? kDefaultStillFraction * *animationDuration : 0.0f;
}

Result<FramePlan> planFrames(const FrameRequest& r) {
  if (Result<void> ok = checkExclusions(r); !ok) return ok.failure();
  if (Result<void> ok = checkValues(r); !ok) return ok.failure();
  Result<Range> chosen = chooseRange(r);
  if (!chosen) return chosen.failure();
  const Range& range = *chosen;

  Result<FramePlan> planned = r.contactSheet ? planContactSheet(range, r) : Result<FramePlan>(FramePlan{});
  if (!planned) return planned;
  FramePlan& plan = *planned;
  if (!r.contactSheet) {
    plan.kind = range.count > 1 ? PlanKind::Sequence : PlanKind::Still;
    plan.totalFrames = range.count;
    plan.largestFrameNumber = frameAt(range, range.count - 1.0, r).number;
    uint64_t begin = 0, end = range.count;
    if (r.shard) {
      const auto [k, n] = *r.shard;
      begin = (uint64_t{k} - 1) * range.count / n;
      end = uint64_t{k} * range.count / n;
    }
    plan.firstIndexInSequence = static_cast<uint32_t>(begin);
    for (uint64_t i = begin; i < end; ++i) {
      PlannedFrame f = frameAt(range, static_cast<double>(i), r);
      f.index = static_cast<uint32_t>(i);
      plan.frames.push_back(f);
    }
  }
  if (std::optional<std::string> warning = pastEndWarning(plan, range, r)) plan.warnings.push_back(*warning);
  return planned;
}

uint32_t frameNumberDigits(const FramePlan& plan) {
  uint32_t digits = 1;
  for (uint32_t n = plan.largestFrameNumber; n >= 10; n /= 10) ++digits;
  return std::max(digits, 4u);
}

bool hasFramePlaceholder(const std::string& pattern) {
  return pattern.find("{frame}") != std::string::npos || pattern.find("{frame:") != std::string::npos;
}

Result<std::string> frameFileName(const std::string& pattern, uint32_t number, uint32_t digits) {
  constexpr std::string_view kOpen = "{frame";
  const auto bad = [&](size_t at) {
    return makeError(fmt::format("--out '{}': '{}' at character {} is not {{frame}} or {{frame:W}} (W from 1 to 9)",
                                 pattern, pattern.substr(at, std::min<size_t>(pattern.size() - at, 10)), at + 1));
  };
  std::string out;
  size_t from = 0;
  for (size_t at = pattern.find(kOpen); at != std::string::npos; at = pattern.find(kOpen, from)) {
    out.append(pattern, from, at - from);
    size_t next = at + kOpen.size();
    uint32_t width = digits;
    if (next < pattern.size() && pattern[next] == ':') {
      if (next + 2 >= pattern.size() || pattern[next + 1] < '1' || pattern[next + 1] > '9' || pattern[next + 2] != '}') {
        return bad(at);
      }
      width = static_cast<uint32_t>(pattern[next + 1] - '0');
      next += 2;
    }
    if (next >= pattern.size() || pattern[next] != '}') return bad(at);
    out += fmt::format("{:0{}}", number, width);
    from = next + 1;
  }
  out.append(pattern, from);
  return out;
}

Result<void> checkFramePattern(const std::string& pattern, bool sequence) {
  if (Result<std::string> name = frameFileName(pattern, 0, 4); !name) return name.failure();
  if (sequence && !hasFramePlaceholder(pattern)) {
    return makeError(fmt::format(
        "--out '{}' has no {{frame}}: a sequence writes one file per frame, and {{frame}} in the name becomes the "
        "frame number (for example --out frames/arm_{{frame}}.png)",
        pattern));
  }
  return {};
}

Result<std::pair<uint32_t, uint32_t>> parseFrameRange(const std::string& text) {
  std::pair<uint32_t, uint32_t> range;
  if (!parsePair(text, ":", range) || range.first > range.second) {
    return makeError("--frames '" + text + "': expected FIRST:LAST, frame numbers with FIRST <= LAST");
  }
  return range;
}

Result<std::pair<uint32_t, uint32_t>> parseContactSheet(const std::string& text) {
  std::pair<uint32_t, uint32_t> grid;
  if (!parsePair(text, "xX", grid)) {
    return makeError("--contact-sheet '" + text + "' is not COLSxROWS (for example 4x3)");
  }
  if (grid.first < 1 || grid.second < 1 || grid.first > kMaxContactSheetCellsPerSide || grid.second > kMaxContactSheetCellsPerSide) {
    return makeError(fmt::format("--contact-sheet {} is out of range: columns and rows from 1 to {}", text,
                                 kMaxContactSheetCellsPerSide));
  }
  return grid;
}

Result<std::pair<uint32_t, uint32_t>> parseShard(const std::string& text) {
  std::pair<uint32_t, uint32_t> shard;
  if (!parsePair(text, "/", shard)) {
    return makeError("--shard '" + text + "' is not K/N (for example 2/8: the second of 8 parts)");
  }
  if (shard.first < 1 || shard.first > shard.second) {
    return makeError("--shard " + text + " is out of range: K/N needs 1 <= K <= N");
  }
  return shard;
}

Result<ShardOption> parseShardOption(const std::string& text) {
  ShardOption option;
  if (text == "auto") {
    option.fromScheduler = true;
    return option;
  }
  Result<std::pair<uint32_t, uint32_t>> fixed = parseShard(text);
  if (!fixed) return makeError(fixed.error() + ", or auto (a batch scheduler's index)");
  option.fixed = *fixed;
  return option;
}

namespace {

// A whole number in [min, max] from variable `name`; errors name it.
Result<uint64_t> schedulerNumber(const EnvironmentLookup& environment, const char* name, uint64_t min, uint64_t max) {
  const std::optional<std::string> text = environment(name);
  if (!text) return makeError(fmt::format("--shard auto: {} is not set", name));
  uint64_t value = 0;
  const char* end = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), end, value);
  if (text->empty() || ec != std::errc() || ptr != end || value < min || value > max) {
    return makeError(fmt::format("--shard auto: {}='{}' is not a whole number from {} to {}", name, *text, min, max));
  }
  return value;
}

}  // namespace

Result<std::pair<uint32_t, uint32_t>> shardFromScheduler(const EnvironmentLookup& environment,
                                                         std::optional<uint32_t> shardCount) {
  constexpr uint64_t kMaxTasks = 1u << 24;  // far more than any array a scheduler runs
  const auto checked = [&](uint64_t index, uint64_t count, const std::string& source) -> Result<std::pair<uint32_t, uint32_t>> {
    if (count < 1 || count > kMaxTasks) return makeError(fmt::format("--shard auto: {} gives {} tasks", source, count));
    if (index >= count) {
      return makeError(fmt::format("--shard auto: {} gives task {} of {} (counting from 0): past the last", source, index, count));
    }
    return std::pair<uint32_t, uint32_t>{static_cast<uint32_t>(index + 1), static_cast<uint32_t>(count)};
  };
  if (environment("SLURM_ARRAY_TASK_ID")) {
    Result<uint64_t> id = schedulerNumber(environment, "SLURM_ARRAY_TASK_ID", 0, UINT32_MAX);
    if (!id) return id.failure();
    uint64_t min = 0, step = 1;
    if (environment("SLURM_ARRAY_TASK_MIN")) {
      Result<uint64_t> v = schedulerNumber(environment, "SLURM_ARRAY_TASK_MIN", 0, *id);
      if (!v) return v.failure();
      min = *v;
    }
    if (environment("SLURM_ARRAY_TASK_STEP")) {
      Result<uint64_t> v = schedulerNumber(environment, "SLURM_ARRAY_TASK_STEP", 1, UINT32_MAX);
      if (!v) return v.failure();
      step = *v;
    }
    if ((*id - min) % step != 0) {
      return makeError(fmt::format("--shard auto: SLURM_ARRAY_TASK_ID={} is not MIN {} plus a multiple of STEP {}", *id, min, step));
    }
    uint64_t count = 0;
    if (environment("SLURM_ARRAY_TASK_COUNT")) {
      Result<uint64_t> v = schedulerNumber(environment, "SLURM_ARRAY_TASK_COUNT", 1, kMaxTasks);
      if (!v) return v.failure();
      count = *v;
    } else if (environment("SLURM_ARRAY_TASK_MAX")) {
      Result<uint64_t> v = schedulerNumber(environment, "SLURM_ARRAY_TASK_MAX", *id, UINT32_MAX);
      if (!v) return v.failure();
      count = (*v - min) / step + 1;
    } else if (shardCount) {
      count = *shardCount;
    } else {
      return makeError("--shard auto: SLURM_ARRAY_TASK_ID is set but neither SLURM_ARRAY_TASK_COUNT nor "
                       "SLURM_ARRAY_TASK_MAX (nor --shard-count)");
    }
    if (shardCount && *shardCount != count) {
      return makeError(fmt::format("--shard auto: the Slurm array has {} tasks but --shard-count says {}", count, *shardCount));
    }
    return checked((*id - min) / step, count, fmt::format("SLURM_ARRAY_TASK_ID={}", *id));
  }
  if (environment("JOB_COMPLETION_INDEX")) {
    Result<uint64_t> index = schedulerNumber(environment, "JOB_COMPLETION_INDEX", 0, UINT32_MAX);
    if (!index) return index.failure();
    if (!shardCount) {
      return makeError("--shard auto: JOB_COMPLETION_INDEX (a Kubernetes Indexed Job) is set; give the job's "
                       "completions with --shard-count N");
    }
    return checked(*index, *shardCount, fmt::format("JOB_COMPLETION_INDEX={} with --shard-count {}", *index, *shardCount));
  }
  if (environment("PARALLEL_SEQ")) {
    Result<uint64_t> seq = schedulerNumber(environment, "PARALLEL_SEQ", 1, UINT32_MAX);
    if (!seq) return seq.failure();
    if (!shardCount) return makeError("--shard auto: PARALLEL_SEQ (GNU parallel) is set; give the job count with --shard-count N");
    return checked(*seq - 1, *shardCount, fmt::format("PARALLEL_SEQ={} with --shard-count {}", *seq, *shardCount));
  }
  return makeError("--shard auto: none of SLURM_ARRAY_TASK_ID (a Slurm job array), JOB_COMPLETION_INDEX (a Kubernetes "
                   "Indexed Job) or PARALLEL_SEQ (GNU parallel) is set; run it under one of them, or give --shard K/N");
}

}  // namespace skinview::app
