#!/usr/bin/env bash
# check_probes.sh CMAKE BUILD_DIR TARGET:yes|no:HEADER...: builds each probe
# target of tests/layering/CMakeLists.txt on its own in BUILD_DIR. "yes" must
# compile; "no" must fail, and fail because HEADER is not found (not for some
# other reason). Prints each verdict, then "N passed, N failed".
set -uo pipefail
cmake="$1" build="$2"; shift 2
passed=0 failed=0
for probe in "$@"; do
  target="${probe%%:*}" rest="${probe#*:}"
  expect="${rest%%:*}" header="${rest#*:}"
  out=$("$cmake" --build "$build" --target "$target" -j 1 2>&1); status=$?
  if [ "$expect" = yes ] && [ $status -eq 0 ]; then
    passed=$((passed + 1)); echo "ok: $target compiles $header"
  elif [ "$expect" = no ] && [ $status -ne 0 ] &&
       grep -qE "$header'?: No such file or directory|'$header' file not found" <<<"$out"; then
    passed=$((passed + 1)); echo "ok: $target cannot include $header"
  else
    failed=$((failed + 1)); echo "FAILED: $target ($header) should $([ "$expect" = yes ] && echo compile || echo "fail, not found")"
    tail -15 <<<"$out" | sed 's/^/  /'
  fi
done
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
