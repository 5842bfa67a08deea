// scanGltfJson: one pass of nlohmann's SAX parser over the glTF JSON, keeping
// only a stack of open containers (bounded by maxJsonDepth) and the few
// fields of buffers, bufferViews and images that decide what tinygltf reads.
#include "engine/model/gltf/gltf_json_scan.hpp"

#include <climits>
#include <nlohmann/json.hpp>

#include "engine/model/gltf/gltf_context.hpp"

namespace skinview::model::gltf {
namespace {

using Json = nlohmann::json;

enum class Table { None, Buffers, BufferViews, Images };

Table tableOf(const std::string& key) {
  if (key == "buffers") return Table::Buffers;
  if (key == "bufferViews") return Table::BufferViews;
  if (key == "images") return Table::Images;
  return Table::None;
}

// One scalar JSON value, as the fields below need it.
struct Scalar {
  std::optional<uint64_t> unsignedValue;  // a non-negative integer (nlohmann's number_unsigned)
  std::optional<int64_t> integerValue;    // any integer
  std::string* text = nullptr;            // a string
  std::optional<bool> boolean;            // true or false
};

class ScanHandler final : public nlohmann::json_sax<Json> {
 public:
  ScanHandler(JsonScan& scan, const GltfLimits& limits) : scan_(scan), limits_(limits) {}

  const std::string& error() const { return error_; }

  bool null() override { return value({}); }
  bool boolean(bool v) override { return value({std::nullopt, std::nullopt, nullptr, v}); }
  bool number_integer(number_integer_t v) override { return value({std::nullopt, v, nullptr, std::nullopt}); }
  bool number_unsigned(number_unsigned_t v) override {
    // tinygltf reads ints as static_cast<int>(get<int64_t>()): mirror that.
    return value({v, static_cast<int64_t>(v), nullptr, std::nullopt});
  }
  bool number_float(number_float_t, const string_t&) override { return value({}); }
  bool string(string_t& v) override { return value({std::nullopt, std::nullopt, &v, std::nullopt}); }
  bool binary(binary_t&) override { return value({}); }
  bool start_object(std::size_t) override { return open(false); }
  bool start_array(std::size_t) override { return open(true); }
  bool key(string_t& k) override {
    stack_.back().key = k;
    return true;
  }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& e) override {
    if (error_.empty()) error_ = std::string("not valid JSON (") + e.what() + ")";
    return false;
  }

 private:
  struct Frame {
    bool array = false;
    std::string key;    // objects: the key of the value being read
    size_t next = 0;    // arrays: the index of the next element
    Table table = Table::None;  // a top-level buffers/bufferViews/images array
    size_t element = 0;         // an element object of such an array: its index
  };

  // Where the value about to be read goes: its top-level table key (depth 1),
  // its element index (depth 2) or its field (depth 3).
  struct Position {
    size_t depth = 0;
    std::string key;  // depth 1 and 3
    size_t index = 0;  // depth 2
  };

  bool count() {
    if (++scan_.values > limits_.maxJsonValues) {
      error_ = "the JSON holds more than " + std::to_string(limits_.maxJsonValues) + " values, the limit";
      return false;
    }
    return true;
  }

  Position position() {
    Position p;
    p.depth = stack_.size();
    if (stack_.empty()) return p;
    Frame& parent = stack_.back();
    if (parent.array) {
      p.index = parent.next++;
    } else {
      p.key = parent.key;
    }
    return p;
  }

  void clearTable(Table t) {
    // A repeated top-level key: the document keeps the last one, as tinygltf's does.
    if (t == Table::Buffers) scan_.buffers.clear();
    if (t == Table::BufferViews) scan_.bufferViews.clear();
    if (t == Table::Images) scan_.images.clear();
  }

  void ensureElement(Table t, size_t index) {
    if (t == Table::Buffers && scan_.buffers.size() <= index) scan_.buffers.resize(index + 1);
    if (t == Table::BufferViews && scan_.bufferViews.size() <= index) scan_.bufferViews.resize(index + 1);
    if (t == Table::Images && scan_.images.size() <= index) scan_.images.resize(index + 1);
  }

  bool open(bool array) {
    if (!count()) return false;
    if (stack_.size() >= limits_.maxJsonDepth) {
      error_ = "the JSON nests deeper than " + std::to_string(limits_.maxJsonDepth) + " levels, the limit";
      return false;
    }
    const Position p = position();
    Frame frame;
    frame.array = array;
    if (p.depth == 1 && !stack_[0].array) {
      const Table t = tableOf(p.key);
      clearTable(t);
      if (array) frame.table = t;
    } else if (p.depth == 2 && stack_[1].table != Table::None) {
      ensureElement(stack_[1].table, p.index);
      frame.element = p.index;
    }
    stack_.push_back(std::move(frame));
    return true;
  }

  bool close() {
    stack_.pop_back();
    return true;
  }

  bool value(const Scalar& v) {
    if (!count()) return false;
    const Position p = position();
    if (p.depth == 1 && !stack_[0].array) clearTable(tableOf(p.key));
    if (p.depth == 2 && stack_[1].table != Table::None) ensureElement(stack_[1].table, p.index);
    // buffers[e].extensions.EXT_meshopt_compression.fallback
    if (p.depth == 5 && stack_[1].table == Table::Buffers && !stack_[2].array && !stack_[3].array &&
        !stack_[4].array && stack_[2].key == "extensions" && stack_[3].key == "EXT_meshopt_compression" &&
        p.key == "fallback") {
      scan_.buffers[stack_[2].element].meshoptFallback = v.boolean.value_or(false);
    }
    if (p.depth != 3 || stack_[1].table == Table::None || stack_[2].array) return true;
    const size_t e = stack_[2].element;
    const auto asInt = [&]() -> std::optional<int> {
      if (!v.integerValue) return std::nullopt;
      return static_cast<int>(*v.integerValue);  // tinygltf's GetInt truncates so
    };
    const auto asText = [&]() -> std::optional<std::string> {
      if (!v.text) return std::nullopt;
      return std::move(*v.text);
    };
    switch (stack_[1].table) {
      case Table::Buffers:
        if (p.key == "uri") scan_.buffers[e].uri = asText();
        if (p.key == "byteLength") scan_.buffers[e].byteLength = v.unsignedValue;
        break;
      case Table::BufferViews:
        if (p.key == "buffer") scan_.bufferViews[e].buffer = asInt();
        if (p.key == "byteOffset") scan_.bufferViews[e].byteOffset = v.unsignedValue.value_or(0);
        if (p.key == "byteLength") scan_.bufferViews[e].byteLength = v.unsignedValue;
        break;
      case Table::Images:
        if (p.key == "uri") scan_.images[e].uri = asText();
        if (p.key == "bufferView") scan_.images[e].bufferView = asInt();
        break;
      case Table::None: break;
    }
    return true;
  }

  JsonScan& scan_;
  const GltfLimits& limits_;
  std::vector<Frame> stack_;
  std::string error_;
};

// Images stored in buffer views: the view must lie inside its buffer, since
// tinygltf 2.7.0 passes its bytes to the decoder unchecked. Indices out of
// range and missing fields are left to tinygltf, which refuses them.
void checkImageViews(const JsonScan& scan) {
  for (size_t i = 0; i < scan.images.size(); ++i) {
    const ScannedImage& image = scan.images[i];
    if (image.uri || !image.bufferView || *image.bufferView < 0) continue;
    const auto v = static_cast<size_t>(*image.bufferView);
    if (v >= scan.bufferViews.size()) continue;
    const ScannedBufferView& view = scan.bufferViews[v];
    if (!view.buffer || *view.buffer < 0 || static_cast<size_t>(*view.buffer) >= scan.buffers.size()) continue;
    const ScannedBuffer& buffer = scan.buffers[static_cast<size_t>(*view.buffer)];
    const std::string where = element("images", i) + ".bufferView: " + element("bufferViews", v);
    if (buffer.meshoptFallback) {
      fail(where + " lies in " + element("buffers", static_cast<size_t>(*view.buffer)) +
           ", an EXT_meshopt_compression fallback buffer, which holds no data");
    }
    if (!view.byteLength || !buffer.byteLength) continue;
    if (*view.byteLength == 0 || *view.byteLength > static_cast<uint64_t>(INT_MAX)) {
      fail(where + " has byteLength " + std::to_string(*view.byteLength) + "; an image needs 1.." +
           std::to_string(INT_MAX) + " bytes");
    }
    if (view.byteOffset > *buffer.byteLength || *view.byteLength > *buffer.byteLength - view.byteOffset) {
      fail(where + " spans bytes " + std::to_string(view.byteOffset) + ".." +
           std::to_string(view.byteOffset + *view.byteLength) + ", outside " +
           element("buffers", static_cast<size_t>(*view.buffer)) + " (" + std::to_string(*buffer.byteLength) +
           " bytes)");
    }
  }
}

}  // namespace

Result<JsonScan> scanGltfJson(std::string_view json, const GltfLimits& limits) {
  JsonScan scan;
  ScanHandler handler(scan, limits);
  // Strict, no comments: the same grammar tinygltf's parse then applies.
  const bool parsed = Json::sax_parse(json.begin(), json.end(), &handler);
  if (!parsed) return makeError(handler.error().empty() ? "not valid JSON" : handler.error());
  try {
    for (size_t b = 0; b < scan.buffers.size(); ++b) {
      // tinygltf 2.7.0 indexes data.at(0) of a .glb buffer of byteLength 0.
      if (scan.buffers[b].byteLength == uint64_t{0}) fail(element("buffers", b) + ".byteLength: is 0; a buffer holds at least 1 byte");
    }
    checkImageViews(scan);
  } catch (const GltfError& e) {
    return makeError(e.what());
  }
  return scan;
}

}  // namespace skinview::model::gltf
