#!/usr/bin/env bash
# check_layers.sh ROOT: the dependency direction app -> engine -> engine_core
# -> vs11, checked on every #include of the tree (issue 18; docs/install.md's
# libraries are these layers). A lower layer naming a higher one fails:
#   vs11/                       only vs11/ and system headers; no Vulkan
#   engine core (anim, skin, scene, model, image, util) and engine/vsskin
#                               no engine/gpu, engine/render, app/; no Vulkan
#   engine/                     no app/
# Prints each violation with file:line, then "N passed, N failed".
set -uo pipefail
root="$1"
passed=0 failed=0
rule() {  # rule NAME PATTERN DIR...
  local name="$1" pattern="$2"; shift 2
  local hits
  hits=$(cd "$root" && grep -rnE --include='*.cpp' --include='*.hpp' --include='*.h' "$pattern" "$@" 2>/dev/null)
  if [ -z "$hits" ]; then
    passed=$((passed + 1)); echo "ok: $name"
  else
    failed=$((failed + 1)); echo "FAILED: $name"; echo "$hits" | sed 's/^/  /'
  fi
}
core=(engine/anim engine/skin engine/scene engine/model engine/image engine/util)
rule "vs11 includes nothing of skinview outside vs11" '#include "(engine|app|shaders|tests)/' vs11
rule "vs11 uses no Vulkan" '#include <vulkan' vs11
rule "engine core and vsskin include no GPU, render or app code" '#include "(engine/gpu|engine/render|app)/' "${core[@]}" engine/vsskin
rule "engine core and vsskin use no Vulkan" '#include <vulkan' "${core[@]}" engine/vsskin
rule "the engine includes no app code" '#include "app/' engine
rule "no product code includes test code" '#include "tests/' vs11 engine app
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
