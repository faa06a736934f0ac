#!/usr/bin/env bash
# tools/build.sh [wasm|native|asan|all] — configure (when needed) and build incrementally. Used by serve.sh
# and tests/run.sh.
#   wasm:   emcmake build in build-wasm/, staged site in build-wasm/site/
#   native: build/ (the tool, unit, CLI and browser tests; TL_SITE_DIR points at the staged site)
#   asan:   build-asan/ with g++ -fsanitize=address,undefined -fno-sanitize-recover=undefined -O1 -g1
#           (TL_SANITIZE): only the core, the tool, tl_core_tests and tl_cli_tests — no wasm, browser
#           tests, fuzz targets or shared-data checks. Not part of "all".
#   JOBS=n  parallel jobs (default: number of cores)
# A build folder configured for another checkout (the clone was moved or copied) or left half
# configured is wiped and configured again, so the script works wherever the clone lives.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"
# Debian's emscripten needs its acorn etc. from /usr/share/nodejs whatever Node runs it (a newer Node
# from elsewhere does not look there; Debian's own Node 18 does already, so this is harmless there).
export NODE_PATH=/usr/share/nodejs
jobs="${JOBS:-$(nproc)}"
what="${1:-all}"
case "$what" in wasm|native|asan|all) ;; *) echo "usage: tools/build.sh [wasm|native|asan|all]" >&2; exit 2 ;; esac

# configure DIR BUILD_TYPE ARGS… — (re)configure DIR unless it is already a complete configuration of this tree.
configure() {
  local dir="$1" type="$2"; shift 2
  local cache="$dir/CMakeCache.txt" home=""
  if [ -f "$cache" ]; then home="$(sed -n 's/^CMAKE_HOME_DIRECTORY:INTERNAL=//p' "$cache")"; fi
  if [ -f "$cache" ] && [ "$home" = "$root" ] && { [ -f "$dir/build.ninja" ] || [ -f "$dir/Makefile" ]; }; then
    return 0   # configured: cmake --build re-runs cmake by itself when a CMakeLists changes
  fi
  if [ -e "$dir" ]; then
    echo "build: $dir is not a complete configuration of $root: configuring it afresh"
    rm -rf "$dir"
  fi
  local gen=()
  if command -v ninja >/dev/null 2>&1; then gen=(-G Ninja); fi
  "$@" -S . -B "$dir" "${gen[@]}" -DCMAKE_BUILD_TYPE="$type"
}

if [ "$what" = wasm ] || [ "$what" = all ]; then
  configure build-wasm Release emcmake cmake
  cmake --build build-wasm -j "$jobs"
fi
if [ "$what" = native ] || [ "$what" = all ]; then
  configure build Release cmake -DTL_SITE_DIR="$root/build-wasm/site"
  cmake --build build -j "$jobs"
fi
if [ "$what" = asan ]; then
  # Debug: assertions stay on (no NDEBUG); TL_SANITIZE's -O1 comes after the build type's flags.
  # A TL_SHARED_DATA_DIR that does not exist leaves the shared-data checks out, TL_SITE_DIR unset the browser tests.
  configure build-asan Debug cmake -DTL_SANITIZE=ON -DTL_SHARED_DATA_DIR=/nonexistent
  cmake --build build-asan -j "$jobs" --target transformlab tl_core_tests tl_cli_tests
fi
