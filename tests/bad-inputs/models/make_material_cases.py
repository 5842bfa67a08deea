#!/usr/bin/env python3
"""Writes the material cases of the bad-input catalogue from good_triangle.gltf.

Each case gives the good triangle one material that breaks one thing. Run it
from this folder:
  python3 make_material_cases.py
"""
import json

with open("good_triangle.gltf") as f:
    GOOD = json.load(f)


def with_material(material):
    doc = json.loads(json.dumps(GOOD))
    doc["meshes"][0]["primitives"][0]["material"] = 0
    doc["materials"] = [material]
    doc["textures"] = [{}]  # no image: the material keeps its factors (a note), the transform is read first
    return doc


def write(name, doc):
    with open(name, "w") as f:
        f.write(json.dumps(doc, separators=(", ", ": ")) + "\n")


# KHR_texture_transform whose scale is infinite as a float (JSON has no NaN
# or infinity, and an overflowing literal is not valid JSON; 1e39 is a finite
# double past the largest float).
write("texture_transform_infinite.gltf",
      with_material({"pbrMetallicRoughness": {"baseColorTexture": {
          "index": 0, "extensions": {"KHR_texture_transform": {"scale": [1e39, 1]}}}}}))

# An emissive texture on a TEXCOORD set glTF cannot have.
write("texcoord_set_out_of_range.gltf",
      with_material({"emissiveFactor": [1, 1, 1], "emissiveTexture": {"index": 0, "texCoord": 40}}))
