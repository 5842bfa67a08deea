#include "vs11/program.hpp"

namespace vs11 {

std::string registerName(RegisterFile file, int32_t index) {
  std::string n = std::to_string(index);
  switch (file) {
    case RegisterFile::Input: return "v" + n;
    case RegisterFile::Temp: return "r" + n;
    case RegisterFile::Const: return "c" + n;
    case RegisterFile::Address: return "a" + n;
    case RegisterFile::OutPos: return "oPos";
    case RegisterFile::OutColor: return "oD" + n;
    case RegisterFile::OutTexcoord: return "oT" + n;
    case RegisterFile::OutFog: return "oFog";
    case RegisterFile::OutPointSize: return "oPts";
  }
  return "?";
}

std::string maskText(uint8_t mask) {
  if ((mask & kMaskAll) == kMaskAll) return "";
  std::string s = ".";
  for (unsigned i = 0; i < 4; ++i)
    if ((mask & (1u << i)) != 0) s += "xyzw"[i];
  return s;
}

}  // namespace vs11
