#!/usr/bin/env bash
# check_layers.sh ROOT: the dependency direction app -> engine -> engine_core
# -> vs11, checked on every #include of the tree (issue 18; docs/install.md's
# libraries are these layers). The build enforces the quoted includes itself
# (each library sees its own headers alone: check_probes.sh); this script also
# checks what a compiler cannot see. A lower layer naming a higher one fails:
#   vs11/                       only vs11/ and system headers; no Vulkan
#   engine core (anim, skin, scene, model, image, util, vsskin, view)
#                               no engine/gpu, engine/render, app/; no Vulkan
#   engine/                     no app/
#   product code                no test code, no relative includes ("../x.hpp"
#                               would bypass the include directories)
# Prints each violation with file:line, then "N passed, N failed".
set -uo pipefail
root="$1"
passed=0 failed=0
verdict() {  # verdict NAME HITS: passes when HITS is empty
  if [ -z "$2" ]; then
    passed=$((passed + 1)); echo "ok: $1"
  else
    failed=$((failed + 1)); echo "FAILED: $1"; echo "$2" | sed 's/^/  /'
  fi
}
rule() {  # rule NAME PATTERN DIR...
  local name="$1" pattern="$2"; shift 2
  verdict "$name" "$(cd "$root" && grep -rnE --include='*.cpp' --include='*.hpp' --include='*.h' "$pattern" "$@" 2>/dev/null)"
}
core=(engine/anim engine/skin engine/scene engine/model engine/image engine/util engine/vsskin engine/view)
rule "vs11 includes nothing of skinview outside vs11" '#include "(engine|app|shaders|tests)/' vs11
rule "vs11 uses no Vulkan" '#include <vulkan' vs11
rule "the engine core includes no GPU, render or app code" '#include "(engine/gpu|engine/render|app)/' "${core[@]}"
rule "the engine core uses no Vulkan" '#include <vulkan' "${core[@]}"
rule "the engine includes no app code" '#include "app/' engine
rule "no product code includes test code" '#include "tests/' vs11 engine app
rule "no product code includes by a relative path" '#include "\.\.?/' vs11 engine app
unlisted=$(cd "$root" && for d in engine/*/; do
  d="${d%/}"; case " ${core[*]} engine/gpu engine/render " in *" $d "*) ;; *) echo "$d: in no layer (add it above)";; esac
done)
verdict "every engine folder belongs to a layer" "$unlisted"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
