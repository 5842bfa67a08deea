#include "engine/model/gltf/gltf_accessor.hpp"

#include "engine/model/gltf/gltf_compression.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>

namespace skinview::model::gltf {
namespace {

const char* componentTypeName(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    default: return "an unknown component type";
  }
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "an unknown type";
  }
}

template <typename List>
std::string listNames(const List& list, const char* (*name)(int)) {
  std::string s;
  for (int v : list) s += (s.empty() ? "" : " or ") + std::string(name(v));
  return s;
}

// One component at `p` as a double, per glTF's normalisation rules.
double decode(const unsigned char* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// A checked window of bytes in a buffer: element k of `count` starts at
// base + k * stride and is `elementBytes` long, all inside the buffer view.
struct ByteWindow {
  const unsigned char* base = nullptr;
  size_t stride = 0;
};

ByteWindow viewWindow(ImportContext& ctx, int viewIndex, size_t byteOffset, size_t count, size_t elementBytes,
                      bool allowStride, const std::string& where) {
  const tinygltf::Model& g = ctx.gltf;
  if (viewIndex < 0 || static_cast<size_t>(viewIndex) >= g.bufferViews.size()) {
    fail(where + ": bufferView " + std::to_string(viewIndex) + " does not exist (the file has " +
         std::to_string(g.bufferViews.size()) + ")");
  }
  if (viewIndex == ctx.placeholderView) {
    fail(where + ": has no bufferView, and no " + kDracoExtension + " data fills it");
  }
  const tinygltf::BufferView& view = g.bufferViews[static_cast<size_t>(viewIndex)];
  const std::string viewName = element("bufferViews", static_cast<size_t>(viewIndex));
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= g.buffers.size()) {
    fail(viewName + ": buffer " + std::to_string(view.buffer) + " does not exist (the file has " +
         std::to_string(g.buffers.size()) + ")");
  }
  // A fallback buffer has its declared length but no bytes: its views must
  // be compressed ones, whose bytes are decoded.
  const auto fallback = ctx.fallbackBuffers.find(view.buffer);
  const bool fallbackBuffer = fallback != ctx.fallbackBuffers.end();
  const uint64_t bufferBytes = fallbackBuffer ? fallback->second : g.buffers[static_cast<size_t>(view.buffer)].data.size();
  if (view.byteOffset > bufferBytes || view.byteLength > bufferBytes - view.byteOffset) {
    fail(viewName + ": bytes " + std::to_string(view.byteOffset) + ".." +
         std::to_string(view.byteOffset + view.byteLength) + " lie outside buffers[" + std::to_string(view.buffer) +
         "] (" + std::to_string(bufferBytes) + " bytes)");
  }
  const unsigned char* viewBytes = nullptr;
  if (isMeshoptView(view)) {
    viewBytes = meshoptViewBytes(ctx, viewIndex).data();
  } else if (fallbackBuffer) {
    fail(viewName + ": lies in buffers[" + std::to_string(view.buffer) + "], an " + kMeshoptExtension +
         " fallback buffer, which holds no data, but has no " + kMeshoptExtension + " of its own");
  } else {
    viewBytes = g.buffers[static_cast<size_t>(view.buffer)].data.data() + view.byteOffset;
  }
  size_t stride = elementBytes;
  if (view.byteStride != 0) {
    if (!allowStride) fail(viewName + ": has a byteStride, which is not allowed here (" + where + ")");
    if (view.byteStride < elementBytes || view.byteStride > 252) {
      fail(viewName + ": byteStride " + std::to_string(view.byteStride) + " is outside " +
           std::to_string(elementBytes) + "..252 for " + where);
    }
    stride = view.byteStride;
  }
  // count >= 1 here; the last element must end inside the view.
  const size_t last = byteOffset + (count - 1) * stride + elementBytes;
  if (byteOffset > view.byteLength || (count - 1) > (view.byteLength - byteOffset) / stride ||
      last > view.byteLength) {
    fail(where + ": " + std::to_string(count) + " elements of " + std::to_string(elementBytes) + " bytes (stride " +
         std::to_string(stride) + ") from byte " + std::to_string(byteOffset) + " do not fit in " + viewName + " (" +
         std::to_string(view.byteLength) + " bytes)");
  }
  return {viewBytes + byteOffset, stride};
}

// Decodes accessor `index` into doubles, sparse substitution applied.
// `integers`: the values are indices, never normalised.
std::vector<double> decodeAccessor(ImportContext& ctx, int index, const AccessorRequest& request,
                                   uint32_t& components, bool integers) {
  const tinygltf::Model& g = ctx.gltf;
  if (index < 0 || static_cast<size_t>(index) >= g.accessors.size()) {
    fail(request.what + ": accessor " + std::to_string(index) + " does not exist (the file has " +
         std::to_string(g.accessors.size()) + ")");
  }
  const tinygltf::Accessor& a = g.accessors[static_cast<size_t>(index)];
  const std::string where = element("accessors", static_cast<size_t>(index)) + " (" + request.what + ")";
  if (std::find(request.types.begin(), request.types.end(), a.type) == request.types.end()) {
    fail(where + ": type " + typeName(a.type) + "; expected " + listNames(request.types, typeName));
  }
  if (std::find(request.componentTypes.begin(), request.componentTypes.end(), a.componentType) ==
      request.componentTypes.end()) {
    fail(where + ": componentType " + componentTypeName(a.componentType) + "; expected " +
         listNames(request.componentTypes, componentTypeName));
  }
  if (a.count == 0) fail(where + ": count is 0");
  // Every count is capped before it sizes anything: a claimed count costs no
  // file bytes when the accessor is sparse without a bufferView, or when a
  // count far past the buffer is refused only by viewWindow below.
  if (a.count > ctx.limits.maxAccessorElements) {
    fail(where + ": count " + std::to_string(a.count) + " is over the limit of " +
         std::to_string(ctx.limits.maxAccessorElements) + " elements");
  }
  components = componentCount(a.type);
  const uint64_t total = uint64_t{a.count} * components;  // <= 2^24 * 16: no overflow
  if (total > ctx.limits.maxAccessorComponents) {
    fail(where + ": count " + std::to_string(a.count) + " of " + typeName(a.type) + " is " + std::to_string(total) +
         " components, over the limit of " + std::to_string(ctx.limits.maxAccessorComponents));
  }
  ctx.decodedComponents += total;
  if (ctx.decodedComponents > ctx.limits.maxDecodedComponents) {
    fail(where + ": the accessor data this file makes us read comes to more than " +
         std::to_string(ctx.limits.maxDecodedComponents) + " components, the limit (an accessor read again counts again)");
  }
  const uint32_t bytes = componentBytes(a.componentType);
  const size_t elementBytes = size_t{components} * bytes;
  // Every window is checked before `out` is allocated.
  std::optional<ByteWindow> dense;
  if (auto draco = ctx.dracoAccessors.find(index); draco != ctx.dracoAccessors.end()) {
    // Filled by decodeDracoPrimitive with exactly count elements; a
    // bufferView the accessor may also name is not read (the extension's rule).
    if (draco->second.size() != a.count * elementBytes) {
      fail(where + ": the " + kDracoExtension + " data holds " + std::to_string(draco->second.size() / elementBytes) +
           " elements, not the accessor's count " + std::to_string(a.count));
    }
    dense = ByteWindow{draco->second.data(), elementBytes};
  } else if (a.bufferView >= 0) {
    dense = viewWindow(ctx, a.bufferView, a.byteOffset, a.count, elementBytes, true, where);
  }
  struct Sparse {
    size_t count = 0;
    int indexType = 0;
    uint32_t indexBytes = 0;
    ByteWindow indices, values;
  };
  std::optional<Sparse> sparse;
  const std::string sw = where + " sparse";
  if (a.sparse.isSparse) {
    const auto& s = a.sparse;
    if (s.count <= 0 || static_cast<size_t>(s.count) > a.count) {
      fail(sw + ": count " + std::to_string(s.count) + " is outside 1.." + std::to_string(a.count));
    }
    Sparse sp;
    sp.count = static_cast<size_t>(s.count);
    sp.indexType = s.indices.componentType;
    sp.indexBytes = componentBytes(sp.indexType);
    if (sp.indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && sp.indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        sp.indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      fail(sw + ".indices: componentType " + componentTypeName(sp.indexType) + "; expected an unsigned integer type");
    }
    sp.indices = viewWindow(ctx, s.indices.bufferView, static_cast<size_t>(s.indices.byteOffset), sp.count,
                            sp.indexBytes, false, sw + ".indices");
    sp.values = viewWindow(ctx, s.values.bufferView, static_cast<size_t>(s.values.byteOffset), sp.count, elementBytes,
                           false, sw + ".values");
    sparse = sp;
  }
  std::vector<double> out(static_cast<size_t>(total), 0.0);  // no bufferView: zeros (then sparse)
  if (dense) {
    for (size_t e = 0; e < a.count; ++e) {
      const unsigned char* p = dense->base + e * dense->stride;
      for (uint32_t c = 0; c < components; ++c) out[e * components + c] = decode(p + c * bytes, a.componentType, a.normalized && !integers);
    }
  }
  if (sparse) {
    double previous = -1.0;
    for (size_t k = 0; k < sparse->count; ++k) {
      const double target = decode(sparse->indices.base + k * sparse->indexBytes, sparse->indexType, false);
      if (target >= static_cast<double>(a.count) || target <= previous) {
        fail(sw + ".indices[" + std::to_string(k) + "] = " + std::to_string(static_cast<uint64_t>(target)) +
             ": indices must increase and stay below the accessor count " + std::to_string(a.count));
      }
      previous = target;
      const size_t e = static_cast<size_t>(target);
      for (uint32_t c = 0; c < components; ++c) {
        out[e * components + c] =
            decode(sparse->values.base + k * elementBytes + c * bytes, a.componentType, a.normalized && !integers);
      }
    }
  }
  return out;
}

}  // namespace

uint32_t componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

std::span<const unsigned char> bufferViewBytes(ImportContext& ctx, int viewIndex, const std::string& where) {
  const tinygltf::Model& g = ctx.gltf;
  if (viewIndex < 0 || static_cast<size_t>(viewIndex) >= g.bufferViews.size()) {
    fail(where + ": bufferView " + std::to_string(viewIndex) + " does not exist (the file has " +
         std::to_string(g.bufferViews.size()) + ")");
  }
  const size_t length = g.bufferViews[static_cast<size_t>(viewIndex)].byteLength;
  if (length == 0) fail(where + ": " + element("bufferViews", static_cast<size_t>(viewIndex)) + " has byteLength 0");
  // One element as long as the view: viewWindow checks the buffer and the range.
  const ByteWindow window = viewWindow(ctx, viewIndex, 0, 1, length, false, where);
  return {window.base, length};
}

uint32_t componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

FloatArray readFloats(ImportContext& ctx, int index, const AccessorRequest& request) {
  FloatArray out;
  std::vector<double> values = decodeAccessor(ctx, index, request, out.components, false);
  out.count = values.size() / out.components;
  out.values.resize(values.size());
  for (size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i])) {
      fail(element("accessors", static_cast<size_t>(index)) + " (" + request.what + "): element " +
           std::to_string(i / out.components) + " is not a finite number");
    }
    out.values[i] = static_cast<float>(values[i]);
  }
  return out;
}

std::vector<uint32_t> readUints(ImportContext& ctx, int index, const AccessorRequest& request,
                                uint32_t* componentsOut) {
  uint32_t components = 0;
  std::vector<double> values = decodeAccessor(ctx, index, request, components, true);
  if (componentsOut) *componentsOut = components;
  std::vector<uint32_t> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) out[i] = static_cast<uint32_t>(values[i]);
  return out;
}

}  // namespace skinview::model::gltf
