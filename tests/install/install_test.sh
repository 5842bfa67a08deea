#!/usr/bin/env bash
# install_test.sh BUILD_DIR WORK_DIR: skinview as a user installs it.
#  1. `cmake --install` into an empty prefix: skinview, its man page, docs,
#     the libraries, their public headers (vs11's internals not) and CMake
#     package are there;
#  2. the installed skinview renders with GPU skinning from another folder,
#     with the build's shader folders out of reach (our vs_1_1 shaders and
#     GLSL are compiled into it);
#  3. a consumer program (consumer/) builds against the installed tree with
#     find_package(skinview) and renders a frame;
#  4. `cpack -G DEB` makes a .deb whose dependencies are Debian package names;
#     `dpkg -x` unpacks it into a temporary root, from where skinview renders.
# Prints "N passed, N failed" last; exit 1 on any failure.
set -uo pipefail
build="$1" work="$2"
rm -rf "$work"; mkdir -p "$work"
passed=0 failed=0
check() {  # check NAME COMMAND...
  local name="$1"; shift
  if "$@" >"$work/$name.log" 2>&1; then passed=$((passed + 1)); echo "ok: $name"
  else failed=$((failed + 1)); echo "FAILED: $name"; tail -20 "$work/$name.log"; fi
}
prefix="$work/prefix"
check install cmake --install "$build" --prefix "$prefix"
check installed_files test -x "$prefix/bin/skinview" -a -f "$prefix/share/man/man1/skinview.1" \
  -a -f "$prefix/share/doc/skinview/README.md" -a -f "$prefix/lib/libengine.a" \
  -a -f "$prefix/include/skinview/engine/gpu/device.hpp" -a -f "$prefix/lib/cmake/skinview/skinviewConfig.cmake"
# The public headers only: vs11's internals and the test support stay out.
check installed_headers test -f "$prefix/include/skinview/vs11/program.hpp" \
  -a -f "$prefix/include/skinview/engine/view/camera.hpp" -a -f "$prefix/include/skinview/engine/vsskin/skinning_shader.hpp" \
  -a -f "$prefix/include/skinview/shaders/shared/frame_uniforms.h" -a ! -e "$prefix/include/skinview/vs11/lexer.hpp" \
  -a ! -e "$prefix/include/skinview/engine/image/golden.hpp" -a ! -e "$prefix/include/skinview/tests"
mkdir -p "$work/elsewhere"
check installed_render_gpu bash -c "cd '$work/elsewhere' && '$prefix/bin/skinview' --validation render --skinning gpu \
  --size 160x120 --out a.png && test -s a.png"
check installed_render_x_model bash -c "cd '$work/elsewhere' && '$prefix/bin/skinview' --validation render \
  /usr/share/assimp/models/X/Testwuson.X --size 160x120 --out x.png && test -s x.png"
check consumer_configure cmake -S "$(dirname "$0")/consumer" -B "$work/consumer" -G Ninja \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release
check consumer_build cmake --build "$work/consumer"
check consumer_run bash -c "'$work/consumer/consumer' '$work/consumer.png' && test -s '$work/consumer.png'"
check deb_package bash -c "cd '$build' && cpack -G DEB -B '$work/deb' >/dev/null && ls '$work/deb'/skinview_*.deb"
deb=$(ls "$work/deb"/skinview_*.deb 2>/dev/null | head -1)
check deb_depends bash -c "dpkg-deb -f '$deb' Depends | tee /dev/stderr | grep -q 'libvulkan1' && dpkg-deb -f '$deb' Depends | grep -q 'libc6'"
check deb_unpack dpkg -x "$deb" "$work/root"
check deb_render bash -c "cd '$work/elsewhere' && '$work/root/usr/bin/skinview' --validation render --skinning gpu \
  --size 160x120 --out deb.png && test -s deb.png"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
