#include "engine/model/gltf/gltf_accessor.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace skinview::model::gltf {
namespace {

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

ByteWindow viewWindow(const ImportContext& ctx, int viewIndex, size_t byteOffset, size_t count, size_t elementBytes,
                      bool allowStride, const std::string& where) {
  const tinygltf::Model& g = ctx.gltf;
  if (viewIndex < 0 || static_cast<size_t>(viewIndex) >= g.bufferViews.size()) {
    fail(where + ": bufferView " + std::to_string(viewIndex) + " does not exist (the file has " +
         std::to_string(g.bufferViews.size()) + ")");
  }
  const tinygltf::BufferView& view = g.bufferViews[static_cast<size_t>(viewIndex)];
  const std::string viewName = element("bufferViews", static_cast<size_t>(viewIndex));
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= g.buffers.size()) {
    fail(viewName + ": buffer " + std::to_string(view.buffer) + " does not exist (the file has " +
         std::to_string(g.buffers.size()) + ")");
  }
  const std::vector<unsigned char>& data = g.buffers[static_cast<size_t>(view.buffer)].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    fail(viewName + ": bytes " + std::to_string(view.byteOffset) + ".." +
         std::to_string(view.byteOffset + view.byteLength) + " lie outside buffers[" + std::to_string(view.buffer) +
         "] (" + std::to_string(data.size()) + " bytes)");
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
  return {data.data() + view.byteOffset + byteOffset, stride};
}

// Decodes accessor `index` into doubles, sparse substitution applied.
// `integers`: the values are indices, never normalised.
std::vector<double> decodeAccessor(const ImportContext& ctx, int index, const AccessorRequest& request,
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
  if (a.count > ctx.limits.maxAccessorElements) {
    fail(where + ": count " + std::to_string(a.count) + " is over the limit of " +
         std::to_string(ctx.limits.maxAccessorElements));
  }
  components = componentCount(a.type);
  const uint32_t bytes = componentBytes(a.componentType);
  const size_t elementBytes = size_t{components} * bytes;
  std::vector<double> out(a.count * components, 0.0);  // no bufferView: zeros (then sparse)
  if (a.bufferView >= 0) {
    const ByteWindow w = viewWindow(ctx, a.bufferView, a.byteOffset, a.count, elementBytes, true, where);
    for (size_t e = 0; e < a.count; ++e) {
      const unsigned char* p = w.base + e * w.stride;
      for (uint32_t c = 0; c < components; ++c) out[e * components + c] = decode(p + c * bytes, a.componentType, a.normalized && !integers);
    }
  }
  if (a.sparse.isSparse) {
    const auto& sparse = a.sparse;
    const std::string sw = where + " sparse";
    if (sparse.count <= 0 || static_cast<size_t>(sparse.count) > a.count) {
      fail(sw + ": count " + std::to_string(sparse.count) + " is outside 1.." + std::to_string(a.count));
    }
    const size_t n = static_cast<size_t>(sparse.count);
    const int indexType = sparse.indices.componentType;
    const uint32_t indexBytes = componentBytes(indexType);
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      fail(sw + ".indices: componentType " + componentTypeName(indexType) + "; expected an unsigned integer type");
    }
    const ByteWindow wi = viewWindow(ctx, sparse.indices.bufferView, static_cast<size_t>(sparse.indices.byteOffset), n,
                                     indexBytes, false, sw + ".indices");
    const ByteWindow wv = viewWindow(ctx, sparse.values.bufferView, static_cast<size_t>(sparse.values.byteOffset), n,
                                     elementBytes, false, sw + ".values");
    double previous = -1.0;
    for (size_t k = 0; k < n; ++k) {
      const double target = decode(wi.base + k * indexBytes, indexType, false);
      if (target >= static_cast<double>(a.count) || target <= previous) {
        fail(sw + ".indices[" + std::to_string(k) + "] = " + std::to_string(static_cast<uint64_t>(target)) +
             ": indices must increase and stay below the accessor count " + std::to_string(a.count));
      }
      previous = target;
      const size_t e = static_cast<size_t>(target);
      for (uint32_t c = 0; c < components; ++c) {
        out[e * components + c] =
            decode(wv.base + k * elementBytes + c * bytes, a.componentType, a.normalized && !integers);
      }
    }
  }
  return out;
}

}  // namespace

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

FloatArray readFloats(const ImportContext& ctx, int index, const AccessorRequest& request) {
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

std::vector<uint32_t> readUints(const ImportContext& ctx, int index, const AccessorRequest& request,
                                uint32_t* componentsOut) {
  uint32_t components = 0;
  std::vector<double> values = decodeAccessor(ctx, index, request, components, true);
  if (componentsOut) *componentsOut = components;
  std::vector<uint32_t> out(values.size());
  for (size_t i = 0; i < values.size(); ++i) out[i] = static_cast<uint32_t>(values[i]);
  return out;
}

}  // namespace skinview::model::gltf
