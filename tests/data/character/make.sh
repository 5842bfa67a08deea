#!/usr/bin/env bash
# The recipe for every file in this folder; run by hand after changing
# make_character.mjs (tests and builds never run it, nor download anything).
# Needs Node.js and the npm registry; the tools are installed in a temporary
# folder at the versions that made the committed files.
#   tests/data/character/make.sh
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
tools="$(mktemp -d)"
trap 'rm -rf "$tools"' EXIT
cd "$tools"
npm init -y >/dev/null
npm install --no-audit --no-fund @gltf-transform/core@4.5.1 @gltf-transform/cli@4.5.1 gltfpack@1.3.0 >/dev/null
cp "$here/make_character.mjs" .
# The plain character: float attributes, no compression.
node make_character.mjs "$here/character.glb"
cd "$here"
rm -f character-meshopt.gltf character-meshopt.bin baseColor.png
# EXT_meshopt_compression as gltfpack writes it (with KHR_mesh_quantization,
# vertices merged and reordered, filter NONE), names kept.
"$tools/node_modules/.bin/gltfpack" -i character.glb -o character-gltfpack.glb -c -kn -km
# EXT_meshopt_compression as glTF-Transform writes it (OCTAHEDRAL,
# QUATERNION and EXPONENTIAL filters), as .gltf + .bin: the fallback buffer
# without a uri in a JSON file.
"$tools/node_modules/.bin/gltf-transform" meshopt character.glb character-meshopt.gltf
# KHR_draco_mesh_compression as glTF-Transform writes it (edgebreaker for the
# body, sequential for the morphed head).
"$tools/node_modules/.bin/gltf-transform" draco character.glb character-draco.glb
ls -l "$here"
