#!/usr/bin/env python3
"""Writes the morph-target cases of the bad-input catalogue from good_triangle.gltf.

Each case adds one morph target (and, for the animation case, a weights
channel) to the good triangle and breaks one thing. Run it from this folder:
  python3 make_morph_cases.py
"""
import base64
import json
import struct

with open("good_triangle.gltf") as f:
    GOOD = json.load(f)


def with_target(extra_buffer=None):
    """The good triangle whose primitive has target 0 = POSITION accessor 0."""
    doc = json.loads(json.dumps(GOOD))
    doc["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 0}]
    if extra_buffer is not None:
        doc["buffers"].append({"byteLength": len(extra_buffer),
                               "uri": "data:application/octet-stream;base64," + base64.b64encode(extra_buffer).decode()})
    return doc


def write(name, doc):
    with open(name, "w") as f:
        f.write(json.dumps(doc, separators=(", ", ": ")) + "\n")


# Two default weights for one target.
doc = with_target()
doc["meshes"][0]["weights"] = [0.5, 0.5]
write("morph_weights_wrong_length.gltf", doc)

# The target's POSITION deltas: two for three vertices.
doc = with_target()
doc["accessors"].append({"bufferView": 0, "componentType": 5126, "count": 2, "type": "VEC3"})
doc["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 4}]
write("morph_delta_count_short.gltf", doc)

# A NaN in vertex 1's delta (buffers[1]: three VEC3 floats).
nan = struct.pack("<9f", 0, 0, 0, float("nan"), 0, 0, 0, 0, 0)
doc = with_target(nan)
doc["bufferViews"].append({"buffer": 1, "byteOffset": 0, "byteLength": 36})
doc["accessors"].append({"bufferView": 4, "componentType": 5126, "count": 3, "type": "VEC3"})
doc["meshes"][0]["primitives"][0]["targets"] = [{"POSITION": 4}]
write("morph_delta_nan.gltf", doc)

# A weights channel with one weight for two keys of one target.
times = struct.pack("<2f", 0, 1) + struct.pack("<1f", 0.5)
doc = with_target(times)
doc["bufferViews"] += [{"buffer": 1, "byteOffset": 0, "byteLength": 8}, {"buffer": 1, "byteOffset": 8, "byteLength": 4}]
doc["accessors"] += [{"bufferView": 4, "componentType": 5126, "count": 2, "type": "SCALAR", "min": [0], "max": [1]},
                     {"bufferView": 5, "componentType": 5126, "count": 1, "type": "SCALAR"}]
doc["animations"] = [{"samplers": [{"input": 4, "output": 5}],
                      "channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}]}]
write("morph_weights_channel_short.gltf", doc)

# Two primitives, the first with one target and the second with none.
doc = with_target()
second = json.loads(json.dumps(GOOD["meshes"][0]["primitives"][0]))
doc["meshes"][0]["primitives"].append(second)
write("morph_targets_differ_between_primitives.gltf", doc)
