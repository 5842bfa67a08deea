#pragma once
// D3D declaration usages (D3DDECLUSAGE) as written in dcl_<usage><index>.
#include <cstdint>
#include <optional>
#include <string_view>

namespace vs11 {

enum class InputUsage : uint8_t {
  Position, BlendWeight, BlendIndices, Normal, PSize, TexCoord, Tangent, Binormal,
  TessFactor, PositionT, Color, Fog, Depth, Sample,
};

constexpr uint32_t kMaxUsageIndex = 15;

// Case-insensitive lookup of "position", "texcoord", ... ; nullopt when unknown.
std::optional<InputUsage> findUsage(std::string_view name);
// Lower-case name.
std::string_view usageName(InputUsage u);

}  // namespace vs11
