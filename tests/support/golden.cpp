#include "tests/support/golden.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include <fmt/format.h>

#include "engine/image/png_io.hpp"

namespace skinview::image {
namespace {

constexpr std::string_view kUpdateHow =
    "run scripts/update-goldens, or re-run the test with SKINVIEW_UPDATE_GOLDEN=1";

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const auto lower = [](char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; };
    if (lower(a[i]) != lower(b[i])) return false;
  }
  return true;
}

// File-name-safe form of a golden name: "render/cube lit" -> "render_cube_lit".
std::string fileSafe(std::string_view name) {
  std::string safe;
  for (const char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '-';
    safe.push_back(keep ? c : '_');
  }
  // A name of only dots would address the folder itself or its parent.
  if (safe.find_first_not_of('.') == std::string::npos) safe = "golden" + safe;
  return safe;
}

std::string jsonString(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(static_cast<unsigned char>(c)));
        } else {
          out.push_back(c);  // UTF-8 passes through unchanged
        }
    }
  }
  out += '"';
  return out;
}

// Missing text -> null.
std::string jsonOptional(const std::optional<std::string>& s) { return s ? jsonString(*s) : std::string("null"); }

// Empty path -> null: the artefact was not written.
std::string jsonPath(const std::filesystem::path& p) { return p.empty() ? "null" : jsonString(p.string()); }

std::string jsonNumber(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string("null"); }

const char* jsonBool(bool b) { return b ? "true" : "false"; }

// The device a picture was made on, as recorded in its text chunks.
struct Device {
  std::optional<std::string> renderer;
  std::optional<std::string> driver;
};

Device deviceOf(const TextChunks& text) { return Device{findText(text, "Renderer"), findText(text, "Driver")}; }

std::string quotedOrUnknown(const std::optional<std::string>& s) {
  return s ? fmt::format("'{}'", *s) : std::string("(not recorded)");
}

std::string describe(const Device& d) {
  return fmt::format("renderer {}, driver {}", quotedOrUnknown(d.renderer), quotedOrUnknown(d.driver));
}

// Lines explaining a renderer/driver difference between baseline and actual,
// or nothing when both agree.
std::string deviceNote(const Device& baseline, const Device& actual) {
  std::string note;
  if (baseline.renderer != actual.renderer) {
    note += fmt::format("  note: Renderer differs: baseline {} vs actual {}\n", quotedOrUnknown(baseline.renderer),
                        quotedOrUnknown(actual.renderer));
  }
  if (baseline.driver != actual.driver) {
    note += fmt::format("  note: Driver differs: baseline {} vs actual {}\n", quotedOrUnknown(baseline.driver),
                        quotedOrUnknown(actual.driver));
  }
  if (!note.empty()) {
    note +=
        "  note: the baseline was recorded on another device or driver; differences may come from that, "
        "not from Skinview\n";
  }
  return note;
}

struct Artefacts {
  std::filesystem::path actual, expected, diff, json;
};

Artefacts artefactsFor(const std::filesystem::path& dir, const std::string& safeName) {
  return Artefacts{dir / (safeName + ".actual.png"), dir / (safeName + ".expected.png"),
                   dir / (safeName + ".diff.png"), dir / (safeName + ".json")};
}

// Written like writePng: to "<path>.tmp", then renamed.
Result<void> writeTextFile(const std::filesystem::path& path, std::string_view content) {
  std::error_code ec;
  if (!path.parent_path().empty()) std::filesystem::create_directories(path.parent_path(), ec);
  if (ec) {
    return makeError(fmt::format("cannot create folder '{}' for '{}': {}", path.parent_path().string(),
                                 path.string(), ec.message()));
  }
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    return makeError(fmt::format("cannot write '{}': {}", path.string(), std::generic_category().message(errno)));
  }
  const bool wrote = std::fwrite(content.data(), 1, content.size(), file) == content.size();
  const int writeErrno = errno;
  const bool closed = std::fclose(file) == 0;
  const int error = !wrote ? writeErrno : errno;
  if (wrote && closed) std::filesystem::rename(temporary, path, ec);
  if (!wrote || !closed || ec) {
    const std::string reason = ec ? ec.message() : std::generic_category().message(error);
    std::filesystem::remove(temporary, ec);
    return makeError(fmt::format("cannot write '{}': {}", path.string(), reason));
  }
  return {};
}

std::string summaryJson(const std::string& name, const CompareResult& r, const CompareThresholds& t,
                        const std::filesystem::path& baselinePath, const Device& baseline, const Device& actual,
                        const Artefacts& written) {
  std::string j = "{\n";
  j += fmt::format("  \"name\": {},\n", jsonString(name));
  j += fmt::format("  \"pass\": {},\n", jsonBool(r.pass));
  j += fmt::format("  \"exact\": {},\n", jsonBool(r.exact));
  j += fmt::format("  \"size_mismatch\": {},\n", jsonBool(r.sizeMismatch));
  j += fmt::format("  \"width\": {},\n  \"height\": {},\n", r.width, r.height);
  j += fmt::format("  \"expected_width\": {},\n  \"expected_height\": {},\n", r.expectedWidth, r.expectedHeight);
  j += fmt::format("  \"differing_pixels\": {},\n", r.differingPixels);
  j += fmt::format("  \"differing_fraction\": {},\n", jsonNumber(r.differingFraction));
  j += fmt::format("  \"unmatched_pixels\": {},\n", r.unmatchedPixels);
  j += fmt::format("  \"max_channel_difference\": {},\n", r.maxChannelDifference);
  j += fmt::format("  \"mean_absolute_difference\": {},\n", jsonNumber(r.meanAbsoluteDifference));
  if (r.firstDifferenceX >= 0) {
    j += fmt::format("  \"first_difference\": [{}, {}],\n", r.firstDifferenceX, r.firstDifferenceY);
  } else {
    j += "  \"first_difference\": null,\n";
  }
  j += fmt::format(
      "  \"thresholds\": {{\"channel_tolerance\": {}, \"neighbourhood_radius\": {}, "
      "\"max_differing_fraction\": {}}},\n",
      t.channelTolerance, t.neighbourhoodRadius, jsonNumber(t.maxDifferingFraction));
  j += fmt::format("  \"baseline_path\": {},\n", jsonPath(baselinePath));
  j += fmt::format("  \"baseline_renderer\": {},\n", jsonOptional(baseline.renderer));
  j += fmt::format("  \"baseline_driver\": {},\n", jsonOptional(baseline.driver));
  j += fmt::format("  \"actual_renderer\": {},\n", jsonOptional(actual.renderer));
  j += fmt::format("  \"actual_driver\": {},\n", jsonOptional(actual.driver));
  j += fmt::format("  \"actual_path\": {},\n", jsonPath(written.actual));
  j += fmt::format("  \"expected_path\": {},\n", jsonPath(written.expected));
  j += fmt::format("  \"diff_path\": {}\n", jsonPath(written.diff));
  j += "}\n";
  return j;
}

// Removes artefacts of `planned` left by an earlier run, so that the output
// folder only ever shows the outcome of the latest check.
void removeStale(const Artefacts& planned) {
  std::error_code ignored;
  for (const auto* p : {&planned.actual, &planned.expected, &planned.diff, &planned.json}) {
    std::filesystem::remove(*p, ignored);
  }
}

// Writes the actual image as an artefact; returns the message line.
std::string writeActual(const Rgba8Image& actual, const TextChunks& metadata, const Artefacts& planned,
                        GoldenOutcome& out) {
  const Result<void> written = writePng(planned.actual, actual, metadata);
  if (!written) return fmt::format("  could not write the actual image: {}\n", written.error());
  out.actualPath = planned.actual;
  return fmt::format("  actual:   {}\n", planned.actual.string());
}

}  // namespace

bool updateRequestedFromEnvironment() {
  const char* value = std::getenv("SKINVIEW_UPDATE_GOLDEN");
  if (value == nullptr) return false;
  const std::string_view v(value);
  return v == "1" || equalsIgnoringCase(v, "true") || equalsIgnoringCase(v, "yes");
}

GoldenOutcome checkGolden(const Rgba8Image& actual, const TextChunks& metadata, const GoldenOptions& options) {
  GoldenOutcome out;
  const std::filesystem::path& baselinePath = options.baselinePath;
  const std::string name = options.name.empty() ? baselinePath.stem().string() : options.name;
  std::filesystem::path dir = options.outputDir;
  if (dir.empty()) {
    std::error_code ec;
    dir = std::filesystem::temp_directory_path(ec);
    if (ec) dir = "/tmp";
    dir /= "skinview-golden";
  }
  const Artefacts planned = artefactsFor(dir, fileSafe(name));
  const Device actualDevice = deviceOf(metadata);
  const std::string header = fmt::format("golden '{}' (baseline '{}')", name, baselinePath.string());
  removeStale(planned);

  std::error_code ec;
  // An error while probing (say, permission) counts as "exists" so that readPng
  // reports the real reason instead of a misleading "does not exist".
  const bool baselineExists = std::filesystem::exists(baselinePath, ec) || ec;

  if (options.update) {
    std::string previous = "new baseline";
    if (baselineExists) {
      const Result<PngFile> old = readPng(baselinePath);
      if (!old) {
        previous = "the previous baseline was unreadable: " + old.error();
      } else {
        const CompareResult before = compareImages(actual, old->image, options.thresholds);
        previous = before.exact ? "pixels unchanged" : "previous baseline vs actual: " + before.summary();
      }
    }
    const Result<void> written = writePng(baselinePath, actual, metadata);
    if (!written) {
      out.message = fmt::format("{}: FAIL: cannot update the baseline: {}\n", header, written.error());
      return out;
    }
    out.pass = true;
    out.updated = true;
    out.result = compareImages(actual, actual, options.thresholds);
    out.message = fmt::format("{}: UPDATED from the actual image ({})\n  recorded: {}\n", header, previous,
                              describe(actualDevice));
    return out;
  }

  out.result.width = actual.width;
  out.result.height = actual.height;
  if (!baselineExists) {
    out.message = fmt::format("{}: FAIL: the baseline does not exist\n", header);
    out.message += writeActual(actual, metadata, planned, out);
    out.message += fmt::format("  actual device: {}\n", describe(actualDevice));
    out.message += fmt::format("  to create it, check the actual image, then {}\n", kUpdateHow);
    return out;
  }
  const Result<PngFile> baseline = readPng(baselinePath);
  if (!baseline) {
    out.message = fmt::format("{}: FAIL: {}\n", header, baseline.error());
    out.message += writeActual(actual, metadata, planned, out);
    out.message += fmt::format("  to replace the baseline, {}\n", kUpdateHow);
    return out;
  }

  out.result = compareImages(actual, baseline->image, options.thresholds);
  out.pass = out.result.pass;
  const Device baselineDevice = deviceOf(baseline->text);
  std::string message = fmt::format("{}: {}\n", header, out.result.summary());
  message += fmt::format("  baseline: {}\n  actual:   {}\n", describe(baselineDevice), describe(actualDevice));
  message += deviceNote(baselineDevice, actualDevice);
  if (out.pass) {
    out.message = std::move(message);
    return out;
  }

  const CompareThresholds& t = options.thresholds;
  message += fmt::format("  thresholds: channel tolerance {}, neighbourhood radius {}, max differing {} %\n",
                         t.channelTolerance, t.neighbourhoodRadius, t.maxDifferingFraction * 100.0);
  message += "  artefacts:\n";
  message += "  " + writeActual(actual, metadata, planned, out);

  std::filesystem::copy_file(baselinePath, planned.expected, std::filesystem::copy_options::overwrite_existing, ec);
  if (ec) {
    message += fmt::format("    could not copy the baseline to '{}': {}\n", planned.expected.string(), ec.message());
  } else {
    out.expectedPath = planned.expected;
    message += fmt::format("    expected: {}\n", planned.expected.string());
  }

  const TextChunks diffText = {
      {"Description", "red: no pixel within tolerance nearby (rule A); yellow: differs at the same position "
                      "(rule B); gray: expected image, dimmed"},
      {"Comment", out.result.summary()}};
  const Result<void> diffWritten =
      writePng(planned.diff, makeDiffImage(actual, baseline->image, options.thresholds), diffText);
  if (!diffWritten) {
    message += fmt::format("    could not write the diff image: {}\n", diffWritten.error());
  } else {
    out.diffPath = planned.diff;
    message += fmt::format("    diff:     {} (red: unmatched, rule A; yellow: differs in place, rule B)\n",
                           planned.diff.string());
  }

  const Artefacts written{out.actualPath, out.expectedPath, out.diffPath, {}};
  const std::string json =
      summaryJson(name, out.result, t, baselinePath, baselineDevice, actualDevice, written);
  const Result<void> jsonWritten = writeTextFile(planned.json, json);
  if (!jsonWritten) {
    message += fmt::format("    could not write the summary: {}\n", jsonWritten.error());
  } else {
    out.summaryJsonPath = planned.json;
    message += fmt::format("    summary:  {}\n", planned.json.string());
  }
  message += fmt::format("  if the new image is right, {}\n", kUpdateHow);
  out.message = std::move(message);
  return out;
}

}  // namespace skinview::image
