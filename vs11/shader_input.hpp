#pragma once
// The forms a vs_1_1 shader comes in, told apart by content (never by the
// file's extension) and compiled to one Program:
//   text      assembly (vs_1_1 / vs.1.1), the text front end (assemble.hpp);
//   bytecode  a binary token stream (bytecode.hpp), little-endian DWORDs;
//   c-array   the stream as C/C++ source holds it: "0xfffe0101, 0x0000001f,
//             ...", with or without braces and a declaration line such as
//             `const DWORD g_vs[] =`, `//` and `/* */` comments, a trailing
//             comma.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vs11/assemble.hpp"
#include "vs11/bytecode.hpp"

namespace vs11 {

enum class ShaderFormat : uint8_t { Auto, Text, Bytecode, CArray };

// "text", "bytecode", "c-array" (and "auto"); nullopt otherwise.
std::optional<ShaderFormat> parseShaderFormat(std::string_view name);

// Bytecode when the first four bytes are a shader version token in either
// byte order (a wrong order is then refused by the decoder with its reason)
// or hold a control character no text has; c-array when the first value
// after comments and a declaration is a hex literal 0xfffe01xx, or when array
// syntax ("[] =", "{") comes with no value at all; text otherwise (an empty
// input included: compileShaderInput refuses it as empty).
ShaderFormat detectShaderFormat(std::string_view bytes);

// The DWORDs of a C array's text, with the line and column of each; errors
// name the line and column (a value above 0xFFFFFFFF, a stray word, a
// missing comma, unbalanced braces, no value at all).
struct DwordArray {
  std::vector<uint32_t> words;
  std::vector<std::pair<uint32_t, uint32_t>> positions;  // (line, column) of each word
  std::vector<Diagnostic> diagnostics;
  bool ok() const { return diagnostics.empty(); }
};
DwordArray parseDwordArray(std::string_view text, const std::string& fileName);

// A little-endian byte string as DWORDs; a length that is not a multiple of
// 4 is an error naming the last whole DWORD.
struct BinaryWords {
  std::vector<uint32_t> words;
  std::string error;  // empty: fine
};
BinaryWords wordsOfBytes(std::string_view bytes);

struct ShaderInput {
  CompileResult compiled;          // the program; diagnostics in the form's terms
  ShaderFormat format = ShaderFormat::Text;  // the form read
  std::vector<uint32_t> tokens;    // bytecode and c-array: the stream
  std::vector<uint32_t> instructionOffsets;  // bytecode and c-array: DWORD offset per instruction
  std::vector<ConstantName> constantNames;   // from a constant table
  std::string annotations;         // text: the source itself; bytecode: the embedded "; @" lines
  bool ok() const { return compiled.ok(); }
};

// Reads `bytes` in `format` (Auto: detectShaderFormat). `dx8Only` refuses
// dcl tokens in a bytecode stream (one given with a D3DVSD declaration).
ShaderInput compileShaderInput(std::string_view bytes, const CompileOptions& options,
                               ShaderFormat format = ShaderFormat::Auto, bool dx8Only = false);

}  // namespace vs11
