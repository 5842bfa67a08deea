#include "app/compare_report.hpp"

#include <cmath>

#include <fmt/core.h>

namespace skinview::app {
namespace {

std::string vec3Text(const glm::dvec4& v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x, v.y, v.z); }
std::string vec4Text(const glm::dvec4& v) {
  return fmt::format("({:.4g}, {:.4g}, {:.4g}, {:.4g})", v.x, v.y, v.z, v.w);
}
std::string errorText(double e) { return std::isinf(e) ? std::string("not finite") : fmt::format("{:.3g}", e); }

const char* plural(uint64_t n) { return n == 1 ? "" : "s"; }

// "and 87 more vertices beyond it" / "" for one.
std::string others(const vsskin::Finding& f, const char* what) {
  if (f.failing <= 1) return "";
  return fmt::format("; {} {} beyond tolerance in all", f.failing, f.failing == 1 ? what : std::string(what) == "vertex" ? "vertices" : "triangles");
}

// What an output is, in words.
std::string outputMeaning(const std::string& name) {
  if (name == "oD0") return "oD0 (diffuse colour)";
  if (name == "oD1") return "oD1 (specular colour)";
  if (name == "oFog") return "oFog (fog)";
  if (name == "oPts") return "oPts (point size)";
  if (name.size() == 3 && name[0] == 'o' && name[1] == 'T') return name + " (texture coordinate " + name.substr(2) + ")";
  return name;
}

bool isColour(const std::string& name) { return name == "oD0" || name == "oD1"; }

}  // namespace

std::vector<std::string> describeChecks(const render::SkinningCheck& check) {
  const vsskin::OutputTolerances& t = check.options().tolerances;
  const VkExtent2D size = check.options().size;
  std::vector<std::string> lines;
  lines.push_back(fmt::format(
      "  positions  oPos captured with an identity transform vs the reference skinner: {:g} of the diagonal "
      "({:.3g} model units)",
      t.position, check.positionTolerance()));
  lines.push_back(fmt::format(
      "  screen     oPos through the camera vs the reference projected on the CPU: {:.3g} px at {}x{} ({:g} of the "
      "image diagonal), depth {:g}",
      check.screenTolerance(), size.width, size.height, t.screen, t.depth));
  std::vector<std::string> colours, others;
  for (size_t slot = vsskin::kRecordColor0; slot < vs11::kCaptureVec4sPerVertex; ++slot) {
    if (check.written()[slot] == 0) continue;
    if (slot < vsskin::kRecordTexcoord0) {
      colours.push_back("oD" + std::to_string(slot - vsskin::kRecordColor0));
    } else if (slot < vsskin::kRecordFogPoint) {
      others.push_back("oT" + std::to_string(slot - vsskin::kRecordTexcoord0));
    } else {
      if (check.written()[slot] & vs11::kMaskX) others.push_back("oFog");
      if (check.written()[slot] & vs11::kMaskY) others.push_back("oPts");
    }
  }
  auto join = [](const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  if (!colours.empty()) {
    lines.push_back(fmt::format("  {:<10} vs the CPU-skinned mesh through the same shader: {:.3g} per channel, saturated",
                                join(colours), t.colour));
  }
  if (!others.empty()) {
    lines.push_back(fmt::format("  {:<10} vs the same: {:g} (relative above 1)", join(others), t.other));
  }
  const vsskin::Finding& tri = check.triangles();
  lines.push_back(fmt::format("  triangles  the {} batch{} draw{} the model's {} triangles: {}", check.batchCount(),
                              check.batchCount() == 1 ? "" : "es", check.batchCount() == 1 ? "s" : "", tri.checked,
                              tri.pass() ? "yes" : "NO (" + trianglesFailure(tri) + ")"));
  if (check.options().pictures) {
    lines.push_back(
        "  picture    the GPU render vs the CPU-skinned render, golden metric off the triangle edges (a pixel an edge "
        "passes through can flip with the last bit of a position: reported, not failed)");
  } else {
    lines.push_back("  picture    not compared (--no-images)");
  }
  return lines;
}

std::string frameFigures(const render::FrameVerdict& v, double diagonal) {
  std::string s = fmt::format("max {:.3e} ({:.2e} of diagonal), rms {:.3e}; screen {:.2e} px", v.positions.max,
                              v.positions.max / diagonal, v.positions.rms, v.screen.max);
  for (const vsskin::Finding& f : v.outputs) s += fmt::format("; {} {:.2e}", f.name, f.max);
  if (v.picture) {
    const image::MaskedCompareResult& p = *v.picture;
    if (p.whole.exact) {
      s += "; picture identical";
    } else if (p.differingOffMask == 0 && p.forgivenPixels == 0) {
      s += fmt::format("; picture within tolerance (max channel difference {})", p.whole.maxChannelDifference);
    } else if (p.differingOffMask == 0) {
      s += fmt::format("; picture: {} pixel{} differ{}, all on triangle edges", p.forgivenPixels,
                       plural(p.forgivenPixels), p.forgivenPixels == 1 ? "s" : "");
    } else {
      s += fmt::format("; picture: {} pixel{} differ{} off the edges ({} unmatched), {} on them", p.differingOffMask,
                       plural(p.differingOffMask), p.differingOffMask == 1 ? "s" : "", p.unmatchedOffMask,
                       p.forgivenPixels);
    }
  }
  return s;
}

std::vector<std::string> frameFailures(const render::FrameVerdict& v, const render::SkinningCheck& check) {
  std::vector<std::string> lines;
  const double diagonal = check.diagonal();
  if (!v.positions.pass()) {
    const vsskin::Finding& f = v.positions;
    const double apart = glm::length(glm::dvec3(f.got - f.want));
    lines.push_back(fmt::format(
        "positions: vertex {} is skinned to {} on the GPU, the reference skinner puts it at {}: {} model units apart "
        "({} of the diagonal; tolerance {:g}; the largest error in the frame {}){}",
        f.first, vec3Text(f.got), vec3Text(f.want), errorText(apart), errorText(apart / diagonal),
        check.options().tolerances.position, errorText(f.max), others(f, "vertex")));
  }
  const std::string transformHint =
      v.positions.pass() ? " (model-space positions agree: the transform after skinning differs; check the "
                           "viewprojection or projection register and its layout=rows|columns)"
                         : "";
  if (!v.screen.pass()) {
    const vsskin::Finding& f = v.screen;
    lines.push_back(fmt::format(
        "screen: vertex {} lands at ({:.2f}, {:.2f}) px on the GPU, the reference projected by the camera at "
        "({:.2f}, {:.2f}) px: {} px apart (tolerance {:.3g} px){}{}",
        f.first, f.got.x, f.got.y, f.want.x, f.want.y, errorText(glm::length(glm::dvec2(f.got - f.want))),
        check.screenTolerance(), others(f, "vertex"), transformHint));
  }
  if (!v.depth.pass()) {
    const vsskin::Finding& f = v.depth;
    lines.push_back(fmt::format("depth: vertex {} has depth {:.6g} on the GPU, the reference {:.6g} (tolerance {:g}){}{}",
                                f.first, f.got.x, f.want.x, check.options().tolerances.depth, others(f, "vertex"),
                                v.screen.pass() ? transformHint : ""));
  }
  const bool geometryAgrees = v.positions.pass() && v.screen.pass();
  for (const vsskin::Finding& f : v.outputs) {
    if (f.pass()) continue;
    std::string hint;
    if (geometryAgrees && isColour(f.name)) {
      hint = " (positions agree: the normals, or what the shader computes from them, are skinned differently)";
    }
    lines.push_back(fmt::format(
        "{}: vertex {} is {} on the GPU, the CPU-skinned mesh through the same shader gives {} (largest difference in "
        "the frame {}; tolerance {:.3g}{}){}{}",
        outputMeaning(f.name), f.first, vec4Text(f.got), vec4Text(f.want), errorText(f.max), f.tolerance,
        isColour(f.name) ? " per channel, after saturation" : "", others(f, "vertex"), hint));
  }
  if (v.picture && !v.picture->pass) {
    const image::MaskedCompareResult& p = *v.picture;
    if (p.whole.sizeMismatch) {
      lines.push_back("picture: the two renders differ in size");
    } else {
      lines.push_back(fmt::format(
          "picture: {} pixel{} differ off the triangle edges, {} of them with no matching colour nearby, first at ({}, "
          "{}) ({:.3g} % of the picture; the budget is {:.3g} %): the GPU render and the CPU-skinned render disagree "
          "beyond what edge coverage explains",
          p.differingOffMask, plural(p.differingOffMask), p.unmatchedOffMask,
          p.firstFailureX >= 0 ? p.firstFailureX : p.whole.firstDifferenceX,
          p.firstFailureY >= 0 ? p.firstFailureY : p.whole.firstDifferenceY, p.differingOffMaskFraction * 100.0,
          check.options().pictureThresholds.maxDifferingFraction * 100.0));
    }
  }
  return lines;
}

std::string trianglesFailure(const vsskin::Finding& f) {
  if (f.pass()) return "";
  if (f.want != glm::dvec4(0.0) || f.got == glm::dvec4(0.0)) {
    return fmt::format("model triangle {} (vertices {}, {}, {}) is not drawn by any batch; {} triangle{} differ",
                       f.first, f.want.x, f.want.y, f.want.z, f.failing, plural(f.failing));
  }
  return fmt::format("a batch draws a triangle of vertices {}, {}, {} that the model does not have; {} triangle{} differ",
                     f.got.x, f.got.y, f.got.z, f.failing, plural(f.failing));
}

std::vector<std::string> failedChecks(const render::FrameVerdict& v) {
  std::vector<std::string> names;
  if (!v.positions.pass()) names.push_back("positions");
  if (!v.screen.pass()) names.push_back("screen");
  if (!v.depth.pass()) names.push_back("depth");
  for (const vsskin::Finding& f : v.outputs) {
    if (!f.pass()) names.push_back(f.name);
  }
  if (v.picture && !v.picture->pass) names.push_back("picture");
  return names;
}

}  // namespace skinview::app
