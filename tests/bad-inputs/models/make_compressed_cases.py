#!/usr/bin/env python3
"""Writes the compressed-mesh cases of the bad-input catalogue.

The good sources, committed beside this script, are good_triangle.gltf
compressed by the npm tools (run once, by hand; nothing downloads at test time):
  gltfpack@1.3.0 -i good_triangle.gltf -o good_triangle_meshopt.glb -c
  gltf-transform@4.5.1 draco good_triangle.gltf good_triangle_draco.glb
Each case breaks one thing in one of them. Run it from this folder:
  python3 make_compressed_cases.py
"""
import json
import struct


def read_glb(name):
    with open(name, "rb") as f:
        data = f.read()
    json_length = struct.unpack_from("<I", data, 12)[0]
    doc = json.loads(data[20:20 + json_length])
    at = 20 + json_length
    bin_length = struct.unpack_from("<I", data, at)[0]
    return doc, bytearray(data[at + 8:at + 8 + bin_length])


def write_glb(name, doc, bin_chunk):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    bin_chunk = bytes(bin_chunk) + b"\0" * (-len(bin_chunk) % 4)
    total = 12 + 8 + len(text) + 8 + len(bin_chunk)
    with open(name, "wb") as f:
        f.write(struct.pack("<4sII", b"glTF", 2, total))
        f.write(struct.pack("<I4s", len(text), b"JSON") + text)
        f.write(struct.pack("<I4s", len(bin_chunk), b"BIN\0") + bin_chunk)


# meshopt: the POSITION stream's header byte no codec version has (0xa0 is version 0).
doc, data = read_glb("good_triangle_meshopt.glb")
data[doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"].get("byteOffset", 0)] = 0xFF
write_glb("meshopt_data_corrupt.glb", doc, data)

# meshopt: a view into the fallback buffer without the extension (nothing to decode).
doc, data = read_glb("good_triangle_meshopt.glb")
del doc["bufferViews"][0]["extensions"]
write_glb("meshopt_view_not_compressed.glb", doc, data)

# meshopt: a filter the extension does not define.
doc, data = read_glb("good_triangle_meshopt.glb")
doc["bufferViews"][0]["extensions"]["EXT_meshopt_compression"]["filter"] = "COLOR"
write_glb("meshopt_filter_unknown.glb", doc, data)

# draco: the stream's "DRACO" magic overwritten.
doc, data = read_glb("good_triangle_draco.glb")
at = doc["bufferViews"][doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["bufferView"]].get("byteOffset", 0)
data[at:at + 5] = b"XXXXX"
write_glb("draco_data_corrupt.glb", doc, data)

# draco: POSITION mapped to an attribute id the stream does not have.
doc, data = read_glb("good_triangle_draco.glb")
doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]["POSITION"] = 7
write_glb("draco_attribute_missing.glb", doc, data)
