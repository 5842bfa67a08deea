#include "vs11/vs_declaration.hpp"

#include <bit>
#include <cctype>

namespace vs11 {
namespace {

constexpr uint32_t kEnd = 0xFFFFFFFFu;

}  // namespace

std::string_view vertexDataTypeName(VertexDataType t) {
  static constexpr std::string_view kNames[] = {"FLOAT1", "FLOAT2", "FLOAT3", "FLOAT4",
                                                "D3DCOLOR", "UBYTE4", "SHORT2", "SHORT4"};
  return kNames[static_cast<size_t>(t)];
}

uint32_t vertexDataTypeBytes(VertexDataType t) {
  static constexpr uint32_t kBytes[] = {4, 8, 12, 16, 4, 4, 4, 8};
  return kBytes[static_cast<size_t>(t)];
}

const DeclaredInput* VertexDeclaration::input(uint32_t reg) const {
  for (const DeclaredInput& i : inputs) {
    if (i.reg == reg) return &i;
  }
  return nullptr;
}

DeclarationResult decodeDeclaration(std::span<const uint32_t> t, const std::string& fileName, uint32_t constantCount,
                                    std::span<const std::pair<uint32_t, uint32_t>> positions) {
  DeclarationResult r;
  auto fail = [&](size_t at, const std::string& message) {
    Diagnostic d;
    d.file = fileName;
    std::string where = "declaration DWORD " + std::to_string(at);
    if (at < positions.size()) {
      where += " (line " + std::to_string(positions[at].first) + ", column " + std::to_string(positions[at].second) + ")";
    } else if (positions.empty()) {
      where += " (byte " + std::to_string(at * 4) + ")";
    }
    d.message = where + ": " + message;
    r.diagnostics.push_back(std::move(d));
    r.declaration = {};
    return r;
  };
  if (t.empty()) return fail(0, "the declaration is empty: it ends with D3DVSD_END() (0xffffffff)");
  if (t.size() > kMaxBytecodeDwords) return fail(0, "over the limit of " + std::to_string(kMaxBytecodeDwords) + " DWORDs");
  std::optional<uint32_t> stream;
  uint32_t offset = 0;
  auto closeStream = [&] {
    if (stream) r.declaration.streamStrides.emplace_back(*stream, offset);
  };
  size_t at = 0;
  while (true) {
    if (at >= t.size()) return fail(at, "the declaration ends without D3DVSD_END() (0xffffffff)");
    const uint32_t token = t[at];
    if (token == kEnd) {
      if (at + 1 != t.size()) return fail(at + 1, std::to_string(t.size() - at - 1) + " DWORDs follow D3DVSD_END()");
      break;
    }
    const uint32_t type = token >> 29;
    switch (type) {
      case 0:  // NOP
        if (token != 0) return fail(at, "NOP token " + dwordHex(token) + " has bits set");
        ++at;
        break;
      case 1: {  // STREAM
        if (token & (1u << 28)) return fail(at, "D3DVSD_STREAM_TESS: tessellator streams are not supported");
        if ((token & 0x0FFFFFF0u) != 0) return fail(at, "STREAM token " + dwordHex(token) + " has reserved bits set");
        const uint32_t number = token & 0xFu;
        for (const auto& [s, stride] : r.declaration.streamStrides) {
          if (s == number) return fail(at, "stream " + std::to_string(number) + " is declared twice");
        }
        if (stream && *stream == number) return fail(at, "stream " + std::to_string(number) + " is declared twice");
        closeStream();
        stream = number;
        offset = 0;
        ++at;
        break;
      }
      case 2: {  // STREAMDATA: REG or SKIP
        if (!stream) return fail(at, "a REG or SKIP token before any D3DVSD_STREAM");
        if (token & (1u << 28)) {  // SKIP
          if ((token & 0x0FF0FFFFu) != 0) return fail(at, "SKIP token " + dwordHex(token) + " has reserved bits set");
          offset += 4 * ((token >> 16) & 0xFu);
        } else {
          if ((token & 0x0FF0FFE0u) != 0) return fail(at, "REG token " + dwordHex(token) + " has reserved bits set");
          const uint32_t dataType = (token >> 16) & 0xFu;
          const uint32_t reg = token & 0x1Fu;
          if (dataType > static_cast<uint32_t>(VertexDataType::Short4)) {
            return fail(at, "REG token " + dwordHex(token) + ": data type " + std::to_string(dataType) +
                                " is not a D3DVSDT type (0 FLOAT1 .. 7 SHORT4)");
          }
          if (reg >= kInputRegisters) return fail(at, "REG token " + dwordHex(token) + ": v" + std::to_string(reg) + " is not v0..v15");
          if (r.declaration.input(reg)) return fail(at, "v" + std::to_string(reg) + " is declared twice");
          const auto vt = static_cast<VertexDataType>(dataType);
          r.declaration.inputs.push_back({reg, vt, *stream, offset});
          offset += vertexDataTypeBytes(vt);
        }
        ++at;
        break;
      }
      case 3: return fail(at, "a TESSELLATOR token (" + dwordHex(token) + "): tessellated normals and UVs are not supported");
      case 4: {  // CONSTMEM
        if ((token & 0x01FFFF80u) != 0) return fail(at, "CONST token " + dwordHex(token) + " has reserved bits set");
        const uint32_t count = (token >> 25) & 0xFu;
        const uint32_t first = token & 0x7Fu;
        if (count == 0) return fail(at, "CONST token " + dwordHex(token) + " loads no register");
        if (first + count > constantCount) {
          return fail(at, "CONST token loads c" + std::to_string(first) + "..c" + std::to_string(first + count - 1) +
                              ", past the " + std::to_string(constantCount) + "-register constant file");
        }
        if (at + 1 + size_t{count} * 4 > t.size()) {
          return fail(at, "the CONST token's " + std::to_string(count * 4) + " values run past the end");
        }
        for (uint32_t k = 0; k < count; ++k) {
          DeclaredConstant c;
          c.reg = first + k;
          for (size_t i = 0; i < 4; ++i) c.value[i] = std::bit_cast<float>(t[at + 1 + k * 4 + i]);
          r.declaration.constants.push_back(c);
        }
        at += 1 + size_t{count} * 4;
        break;
      }
      case 5: {  // EXT: skipped
        const uint32_t count = (token >> 24) & 0x1Fu;
        if (at + 1 + count > t.size()) return fail(at, "the EXT token's " + std::to_string(count) + " DWORDs run past the end");
        at += 1 + count;
        break;
      }
      default: return fail(at, "token " + dwordHex(token) + " is of no D3DVSD type (" + std::to_string(type) + ")");
    }
  }
  closeStream();
  return r;
}

DeclarationResult readDeclaration(std::string_view bytes, const std::string& fileName, uint32_t constantCount) {
  // Text when its first bytes are all printable or white space (every
  // declaration token has a zero or high byte among its four), or when it is
  // not a whole number of DWORDs; binary otherwise.
  bool text = bytes.size() % 4 != 0;
  if (!text && !bytes.empty()) {
    text = true;
    for (size_t i = 0; i < bytes.size() && i < 16; ++i) {
      const auto c = static_cast<unsigned char>(bytes[i]);
      if (!std::isprint(c) && !std::isspace(c)) text = false;
    }
  }
  if (!text) {
    BinaryWords words = wordsOfBytes(bytes);
    return decodeDeclaration(words.words, fileName, constantCount);
  }
  DwordArray array = parseDwordArray(bytes, fileName);
  if (!array.ok()) {
    DeclarationResult r;
    r.diagnostics = std::move(array.diagnostics);
    return r;
  }
  return decodeDeclaration(array.words, fileName, constantCount, array.positions);
}

}  // namespace vs11
