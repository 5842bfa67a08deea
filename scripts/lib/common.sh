# Shared by the scripts/ commands: package installation and the build.
# Sourced, not run. Everything here is idempotent and quick when nothing changed.

SKINVIEW_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"

# The Debian 12 packages skinview builds, runs and tests with.
SKINVIEW_PACKAGES=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  glslang-dev glslang-tools spirv-tools
  libglfw3-dev libglm-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libpng-dev zlib1g-dev libdeflate-dev libcli11-dev libfmt-dev
  libmeshoptimizer-dev libdraco-dev
  libimgui-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libmojoshader-dev assimp-testmodels assimp-utils
  ffmpeg
  xvfb xauth
  help2man dpkg-dev
)

# Extra packages of the fuzzing tree (scripts/fuzz): clang 14 and its runtime
# libraries (libclang-rt-14-dev holds libFuzzer, ASan and UBSan), and
# coreutils' base64 for the reproducers printed in CI logs.
SKINVIEW_FUZZ_PACKAGES=(clang-14 libclang-rt-14-dev coreutils)

log() { printf '[skinview] %s\n' "$*" >&2; }
die() { printf '[skinview] error: %s\n' "$*" >&2; exit 1; }

# Installs the packages of SKINVIEW_PACKAGES that are missing (apt-get, as
# root or through sudo). Does nothing, and needs no network, when all are there.
ensure_packages() {
  local missing=() p
  for p in "${SKINVIEW_PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  log "installing Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null 2>&1 || die "missing packages (${missing[*]}) and no sudo: install them as root"
    sudo=(sudo)
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -q || die "apt-get update failed"
  "${sudo[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}" || die "apt-get install failed"
}

# configure_build DIR [cmake options...]: configures DIR once (again only when
# the options change), then builds it. Extra targets: SKINVIEW_TARGETS.
configure_build() {
  local dir="$1"; shift
  # The stamp holds the options and the revision of the flags below, so a
  # change of either configures again.
  local stamp="$dir/.skinview-options" options="flags-2 $*"
  if [ ! -f "$dir/build.ninja" ] || [ "$(cat "$stamp" 2>/dev/null)" != "$options" ]; then
    log "configuring $dir"
    # RelWithDebInfo with line tables only (-g1): backtraces and gdb's line
    # stepping work, and the build takes about a third less time than with
    # full -g (what keeps CI's whole run inside its 20 minutes). A build
    # directory of your own with -DCMAKE_BUILD_TYPE=Debug has everything.
    cmake -S "$SKINVIEW_ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" \
      "$@" >/dev/null \
      || die "cmake configure failed (run: cmake -S $SKINVIEW_ROOT -B $dir -G Ninja)"
    printf '%s' "$options" > "$stamp"
  fi
  log "building $dir"
  cmake --build "$dir" --parallel "$(nproc)" ${SKINVIEW_TARGETS:+--target $SKINVIEW_TARGETS} || die "build failed"
}
