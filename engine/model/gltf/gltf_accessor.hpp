#pragma once
// Reading glTF accessors into plain arrays, with every bound checked: the
// accessor, its buffer view and buffer, offsets, stride and count, sparse
// substitution, and normalised integer conversion (glTF 2.0, section 3.11).
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include "engine/model/gltf/gltf_context.hpp"

namespace skinview::model::gltf {

// What a reader accepts: one of `types` (TINYGLTF_TYPE_VEC3, ...) and one of
// `componentTypes` (TINYGLTF_COMPONENT_TYPE_FLOAT, ...). `what` names the use
// for messages ("POSITION of meshes[0].primitives[1]").
struct AccessorRequest {
  std::string what;
  std::initializer_list<int> types;
  std::initializer_list<int> componentTypes;
};

struct FloatArray {
  uint32_t components = 0;  // per element
  size_t count = 0;         // elements
  std::vector<float> values;  // count * components
  float at(size_t element, uint32_t component) const { return values[element * components + component]; }
};

// Both readers check the accessor against GltfLimits (its count and
// components) and charge it to ctx.decodedComponents before allocating.
//
// Reads accessor `index` as floats: float components as they are, normalised
// integers mapped to [0, 1] or [-1, 1] as glTF specifies, other integers as
// their values.
FloatArray readFloats(ImportContext& ctx, int index, const AccessorRequest& request);

// Reads an integer accessor (indices, joints) as uint32 values.
std::vector<uint32_t> readUints(ImportContext& ctx, int index, const AccessorRequest& request,
                                uint32_t* componentsOut = nullptr);

// All bytes of bufferView `viewIndex` (at least one), checked against its
// buffer, decoded first when the view is meshopt-compressed. `where` names
// the referring element. The bytes live as long as ctx.
std::span<const unsigned char> bufferViewBytes(ImportContext& ctx, int viewIndex, const std::string& where);

// The byte size of one component of a glTF componentType (0 when unknown).
uint32_t componentBytes(int componentType);

// The component count of a glTF type (SCALAR 1 ... MAT4 16).
uint32_t componentCount(int type);

}  // namespace skinview::model::gltf
