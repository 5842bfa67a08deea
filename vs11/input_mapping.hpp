#pragma once
// Vertex inputs: which attribute location each v register reads.
//
// One table maps (usage, usage index) to a location. It is the DX8 register convention
// extended, so a DX8 shader's vN and the equivalent DX9 dcl land on the same location:
//   position0 0, blendweight0 1, blendindices0 2, normal0 3, psize0 4, color0 5, color1 6,
//   texcoord0..7 7..14, position1 15, normal1 16, tangent0 17, binormal0 18, tessfactor0 19,
//   positiont0 20, fog0 21, depth0 22, sample0 23, blendweight1 24, blendindices1 25,
//   color2 26, color3 27, tangent1 28, binormal1 29.
// Other (usage, index) pairs have no location (a validation error when declared); every
// location is below 32, the Vulkan input limit of the software stack.
// DX8 shaders (no dcl) use the convention v0 position, v1 blendweight, v2 blendindices,
// v3 normal, v4 psize, v5 color0, v6 color1, v7..v14 texcoord0..7, v15 position1 (so vN reads
// location N). A caller may override per register ("v2=blendindices,v3=normal,v7=texcoord0").
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vs11/input_usage.hpp"
#include "vs11/program.hpp"

namespace vs11 {

constexpr uint32_t kMaxAttributeLocations = 32;

std::optional<uint32_t> attributeLocation(InputUsage usage, uint32_t usageIndex);

struct InputSemantic {
  InputUsage usage = InputUsage::Position;
  uint32_t usageIndex = 0;
  friend bool operator==(const InputSemantic&, const InputSemantic&) = default;
};

// The DX8 convention for v<reg> (reg 0..15).
InputSemantic dx8ConventionSemantic(uint32_t reg);

struct InputOverride {
  uint32_t reg = 0;  // v register number
  InputSemantic semantic;
};

struct InputOverrideParse {
  std::vector<InputOverride> overrides;
  std::string error;  // empty on success
};

// Parses "v2=blendindices,v3=normal,v7=texcoord0" (whitespace allowed, case-insensitive,
// usage index defaults to 0). Fails on bad registers, unknown usages or repeated registers.
InputOverrideParse parseInputOverrides(std::string_view text);

struct InputBinding {
  bool used = false;  // declared (DX9) or read (DX8) by the program
  InputSemantic semantic;
  std::optional<uint32_t> location;  // nullopt when the semantic has no table entry
};

// Binding per v register. DX9: from the dcl lines; DX8: the convention for registers the
// program reads. Overrides replace either (and mark the register used).
std::array<InputBinding, kInputRegisters> resolveInputBindings(const Program& program,
                                                               const std::vector<InputOverride>& overrides = {});

}  // namespace vs11
