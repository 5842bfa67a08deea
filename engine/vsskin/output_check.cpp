#include "engine/vsskin/output_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace skinview::vsskin {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

glm::dvec4 toDouble(const vs11::Vec4& v) { return {v.x, v.y, v.z, v.w}; }

// Accumulates one finding: every error, the rms, and the lowest model vertex
// beyond tolerance with its values.
class FindingBuilder {
 public:
  FindingBuilder(std::string name, double tolerance) {
    f_.name = std::move(name);
    f_.tolerance = tolerance;
  }
  void add(double error, int64_t modelIndex, const glm::dvec4& got, const glm::dvec4& want) {
    if (!std::isfinite(error)) error = kInfinity;
    ++f_.checked;
    f_.max = std::max(f_.max, error);
    sum_ += error * error;
    if (error > f_.tolerance) {  // NaN cannot get here: it became infinite
      ++f_.failing;
      if (f_.first < 0 || modelIndex < f_.first) {
        f_.first = modelIndex;
        f_.got = got;
        f_.want = want;
      }
    }
  }
  Finding finish() {
    f_.rms = f_.checked == 0 ? 0.0 : std::sqrt(sum_ / static_cast<double>(f_.checked));
    return std::move(f_);
  }

 private:
  Finding f_;
  double sum_ = 0.0;
};

double saturate(double v) { return std::isnan(v) ? v : std::clamp(v, 0.0, 1.0); }

std::string outputName(size_t slot, unsigned component) {
  if (slot == kRecordColor0 || slot == kRecordColor0 + 1) return "oD" + std::to_string(slot - kRecordColor0);
  if (slot >= kRecordTexcoord0 && slot < kRecordFogPoint) return "oT" + std::to_string(slot - kRecordTexcoord0);
  return component == 0 ? "oFog" : "oPts";
}

// The error of one output of one vertex over the components in `mask`.
// Colours: the channel difference after saturation; the rest relative above 1.
double outputError(size_t slot, uint8_t mask, const vs11::Vec4& got, const vs11::Vec4& want) {
  double e = 0.0;
  for (unsigned c = 0; c < 4; ++c) {
    if ((mask & (1u << c)) == 0) continue;
    double d = 0.0;
    if (slot == kRecordColor0 || slot == kRecordColor0 + 1) {
      d = std::abs(saturate(got[c]) - saturate(want[c]));
    } else {
      d = std::abs(double{got[c]} - double{want[c]}) / std::max(1.0, std::abs(double{want[c]}));
    }
    if (!std::isfinite(d)) return kInfinity;
    e = std::max(e, d);
  }
  return e;
}

using Triangle = std::array<uint32_t, 3>;

// The rotation of a triangle that starts at its smallest vertex (winding kept).
Triangle canonical(uint32_t a, uint32_t b, uint32_t c) {
  if (a <= b && a <= c) return {a, b, c};
  if (b <= a && b <= c) return {b, c, a};
  return {c, a, b};
}

}  // namespace

std::array<uint8_t, vs11::kCaptureVec4sPerVertex> writtenOutputs(const vs11::Program& program) {
  std::array<uint8_t, vs11::kCaptureVec4sPerVertex> written{};
  for (const vs11::Instruction& in : program.instructions) {
    const vs11::DestOperand& d = in.dst;
    switch (d.file) {
      case vs11::RegisterFile::OutPos: written[kRecordPosition] |= d.mask; break;
      case vs11::RegisterFile::OutColor:
        if (d.index >= 0 && d.index < 2) written[kRecordColor0 + static_cast<size_t>(d.index)] |= d.mask;
        break;
      case vs11::RegisterFile::OutTexcoord:
        if (d.index >= 0 && d.index < static_cast<int32_t>(vs11::kTexcoordOutputs)) {
          written[kRecordTexcoord0 + static_cast<size_t>(d.index)] |= d.mask;
        }
        break;
      case vs11::RegisterFile::OutFog: written[kRecordFogPoint] |= vs11::kMaskX; break;
      case vs11::RegisterFile::OutPointSize: written[kRecordFogPoint] |= vs11::kMaskY; break;
      default: break;
    }
  }
  return written;
}

Finding checkPositions(std::span<const OutputRecord> captured, std::span<const uint32_t> sourceVertex,
                       std::span<const glm::vec3> reference, double tolerance) {
  FindingBuilder b("positions", tolerance);
  for (size_t v = 0; v < captured.size() && v < sourceVertex.size(); ++v) {
    const uint32_t s = sourceVertex[v];
    const glm::dvec4 want{glm::dvec3(reference[s]), 1.0};
    const glm::dvec4 got(captured[v][kRecordPosition].x, captured[v][kRecordPosition].y,
                         captured[v][kRecordPosition].z, 1.0);
    b.add(glm::length(glm::dvec3(got) - glm::dvec3(want)), s, got, want);
  }
  return b.finish();
}

glm::dvec3 clipToScreen(const glm::dvec4& clip, uint32_t width, uint32_t height) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(clip.w > 0.0) || !std::isfinite(clip.x) || !std::isfinite(clip.y) || !std::isfinite(clip.z) ||
      !std::isfinite(clip.w)) {
    return glm::dvec3(nan);
  }
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  // gpu::setViewportYUp: clip y = +1 is the top row.
  return {(ndc.x + 1.0) * 0.5 * width, (1.0 - ndc.y) * 0.5 * height, ndc.z};
}

std::vector<glm::dvec3> projectToScreen(std::span<const glm::vec3> reference, const glm::dmat4& viewProjection,
                                        uint32_t width, uint32_t height) {
  std::vector<glm::dvec3> screen(reference.size());
  for (size_t v = 0; v < reference.size(); ++v) {
    screen[v] = clipToScreen(viewProjection * glm::dvec4(glm::dvec3(reference[v]), 1.0), width, height);
  }
  return screen;
}

ScreenFindings checkScreen(std::span<const OutputRecord> captured, std::span<const uint32_t> sourceVertex,
                           std::span<const glm::dvec3> referenceScreen, uint32_t width, uint32_t height,
                           double tolerancePixels, double toleranceDepth, std::span<uint8_t> vertexOk) {
  FindingBuilder screen("screen", tolerancePixels);
  FindingBuilder depth("depth", toleranceDepth);
  for (size_t v = 0; v < captured.size() && v < sourceVertex.size(); ++v) {
    const uint32_t s = sourceVertex[v];
    const glm::dvec3 want = referenceScreen[s];
    const glm::dvec3 got = clipToScreen(toDouble(captured[v][kRecordPosition]), width, height);
    const double pixels = glm::length(glm::dvec2(got) - glm::dvec2(want));
    const double dz = std::abs(got.z - want.z);
    screen.add(pixels, s, glm::dvec4(got.x, got.y, 0.0, 0.0), glm::dvec4(want.x, want.y, 0.0, 0.0));
    depth.add(dz, s, glm::dvec4(got.z, 0.0, 0.0, 0.0), glm::dvec4(want.z, 0.0, 0.0, 0.0));
    const bool ok = std::isfinite(pixels) && pixels <= tolerancePixels && std::isfinite(dz) && dz <= toleranceDepth;
    if (!ok && s < vertexOk.size()) vertexOk[s] = 0;
  }
  return {screen.finish(), depth.finish()};
}

std::vector<Finding> checkOutputs(std::span<const OutputRecord> got, std::span<const uint32_t> gotSource,
                                  std::span<const OutputRecord> want, std::span<const uint32_t> wantSource,
                                  size_t modelVertices, const std::array<uint8_t, vs11::kCaptureVec4sPerVertex>& written,
                                  const OutputTolerances& tolerances) {
  // Model vertex -> its (first) record in `want`.
  constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> wantRecord(modelVertices, kNone);
  for (size_t w = 0; w < want.size() && w < wantSource.size(); ++w) {
    if (wantSource[w] < modelVertices && wantRecord[wantSource[w]] == kNone) {
      wantRecord[wantSource[w]] = static_cast<uint32_t>(w);
    }
  }
  std::vector<Finding> findings;
  for (size_t slot = kRecordColor0; slot < vs11::kCaptureVec4sPerVertex; ++slot) {
    // oFog and oPts share the last slot; each is a finding of its own.
    const unsigned parts = slot == kRecordFogPoint ? 2 : 1;
    for (unsigned part = 0; part < parts; ++part) {
      const uint8_t mask = slot == kRecordFogPoint ? static_cast<uint8_t>(written[slot] & (1u << part)) : written[slot];
      if (mask == 0) continue;
      const bool colour = slot < kRecordTexcoord0;
      FindingBuilder b(outputName(slot, part), colour ? tolerances.colour : tolerances.other);
      for (size_t v = 0; v < got.size() && v < gotSource.size(); ++v) {
        const uint32_t s = gotSource[v];
        const uint32_t w = s < modelVertices ? wantRecord[s] : kNone;
        const glm::dvec4 g = toDouble(got[v][slot]);
        if (w == kNone) {
          b.add(kInfinity, s, g, glm::dvec4(std::numeric_limits<double>::quiet_NaN()));
          continue;
        }
        b.add(outputError(slot, mask, got[v][slot], want[w][slot]), s, g, toDouble(want[w][slot]));
      }
      findings.push_back(b.finish());
    }
  }
  return findings;
}

Finding checkTriangles(const BatchedMesh& batched, std::span<const uint32_t> modelIndices) {
  Finding f;
  f.name = "triangles";
  // (canonical triangle, model triangle number) for the model; the batched
  // triangles mapped to model vertices, canonical, sorted.
  std::vector<std::pair<Triangle, uint32_t>> model;
  model.reserve(modelIndices.size() / 3);
  for (size_t t = 0; t + 2 < modelIndices.size(); t += 3) {
    model.push_back({canonical(modelIndices[t], modelIndices[t + 1], modelIndices[t + 2]), static_cast<uint32_t>(t / 3)});
  }
  std::vector<Triangle> drawn;
  drawn.reserve(batched.indices.size() / 3);
  bool outOfRange = false;
  for (size_t t = 0; t + 2 < batched.indices.size(); t += 3) {
    Triangle mapped{};
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t i = batched.indices[t + k];
      if (i >= batched.sourceVertex.size()) {
        outOfRange = true;
        mapped[k] = std::numeric_limits<uint32_t>::max();
      } else {
        mapped[k] = batched.sourceVertex[i];
      }
    }
    drawn.push_back(canonical(mapped[0], mapped[1], mapped[2]));
  }
  std::sort(model.begin(), model.end());
  std::sort(drawn.begin(), drawn.end());
  f.checked = model.size();
  // Walk both sorted lists: model triangles not drawn, drawn ones not in the model.
  size_t i = 0, j = 0;
  int64_t firstMissing = -1;
  Triangle missing{}, extra{};
  bool haveExtra = false;
  while (i < model.size() || j < drawn.size()) {
    if (j == drawn.size() || (i < model.size() && model[i].first < drawn[j])) {
      ++f.failing;
      if (firstMissing < 0 || model[i].second < firstMissing) {
        firstMissing = model[i].second;
        missing = model[i].first;
      }
      ++i;
    } else if (i == model.size() || drawn[j] < model[i].first) {
      ++f.failing;
      if (!haveExtra) extra = drawn[j];
      haveExtra = true;
      ++j;
    } else {
      ++i;
      ++j;
    }
  }
  if (outOfRange && f.failing == 0) ++f.failing;  // cannot match, but be explicit
  f.max = static_cast<double>(f.failing);
  if (firstMissing >= 0) {
    f.first = firstMissing;
    f.want = glm::dvec4(missing[0], missing[1], missing[2], 0.0);
  } else if (haveExtra) {
    f.first = 0;
    f.got = glm::dvec4(extra[0], extra[1], extra[2], 0.0);
  }
  return f;
}

}  // namespace skinview::vsskin
