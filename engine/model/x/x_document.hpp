#pragma once
// The generic layer of the DirectX .x importer: a file (text, binary, or either
// MSZIP-compressed; 32- or 64-bit floats) read into a tree of data objects,
// with template declarations skipped. Nothing here knows what a Mesh or a
// Frame is (x_model.cpp does); every value and object keeps where it came
// from, a line of a text file or a byte offset of a binary one, so that the
// model layer's messages can name it.
//
// Format facts (docs/x-import.md): a 16-byte header "xof 0303txt 0032"
// (magic, major and minor version, 'txt ' 'bin ' 'tzip' 'bzip', float size
// '0032' or '0064'). Compressed files hold after the header a DWORD (the
// uncompressed size, header included), then blocks of WORD uncompressed size,
// WORD compressed size (counting the "CK" that follows), "CK" and raw deflate
// data whose dictionary is the previous 32 KiB of output. Binary files are
// WORD token ids: 1 name (DWORD count, bytes), 2 string (count, bytes; its
// terminator follows as a token), 3 integer (DWORD), 5 GUID (16 bytes),
// 6 integer list (count, DWORDs), 7 float list (count, floats), 10/11 braces,
// 19/20 comma and semicolon, 12-18 other punctuation, 31 `template`, 40-52
// the keywords of template declarations.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/util/result.hpp"

namespace skinview::model::x {

// The caps that keep a hostile file bounded (docs/limits.md).
struct XLimits {
  uint64_t maxFileBytes = 256ull << 20;          // the file as stored
  uint64_t maxDecompressedBytes = 512ull << 20;  // a compressed file's content (a zip bomb stops here)
  uint64_t maxValues = 1ull << 26;               // numbers and strings in all objects
  uint32_t maxDepth = 64;                        // nesting of data objects
  uint32_t maxStringBytes = 1u << 16;            // one name or string
};

// Where something is: a 1-based line of a text file, or a byte offset (of
// the decompressed content, after the header) of a binary one.
struct XWhere {
  bool binary = false;
  uint64_t at = 0;
  std::string text() const;  // "line 12" or "byte 4567"
};

struct XValue {
  bool isString = false;
  double number = 0.0;
  std::string string;
  XWhere where;
};

// A reference to another data object by name: "{ Name }".
struct XReference {
  std::string name;
  XWhere where;
};

struct XObject {
  std::string type;  // the template's name: "Frame", "Mesh", ...
  std::string name;  // may be empty
  XWhere where;
  std::vector<XValue> values;  // the flat member data, in order
  std::vector<XObject> children;
  std::vector<XReference> references;
};

struct XDocument {
  std::string format;      // "txt ", "bin ", "tzip", "bzip"
  uint32_t floatBits = 32;
  std::vector<XObject> objects;            // the top level, in file order
  std::vector<std::string> templates;      // declared templates (skipped), by name
};

// "Mesh 'body'", or "Mesh" for an unnamed object: how messages name an object.
std::string label(const XObject& object);

// Reads `bytes`; errors start with `fileName` and name the line or byte.
Result<XDocument> readXDocument(std::string_view bytes, const std::string& fileName, const XLimits& limits = {});

// A cursor over an object's values, for the model layer: each read fails
// with a message naming the object, the member and where.
class XReader {
 public:
  XReader(const XObject& object, const std::string& fileName) : o_(object), file_(fileName) {}
  Result<double> number(std::string_view member);
  Result<uint32_t> count(std::string_view member, uint64_t max);  // a whole number 0..max
  Result<std::string> string(std::string_view member);
  bool atEnd() const { return next_ >= o_.values.size(); }
  // "walk.x: line 12: Mesh 'body': " (the position of the next value, or of the object).
  std::string where() const;

 private:
  const XObject& o_;
  const std::string& file_;
  size_t next_ = 0;
};

}  // namespace skinview::model::x
