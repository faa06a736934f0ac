#!/usr/bin/env bash
# tests/run.sh [ctest args…] — the README's test command: bootstrap, build wasm, native and the sanitizer
# build, run every test (unit, CLI, fuzz, browser) with ctest, then the unit and CLI tests again under
# AddressSanitizer + UndefinedBehaviorSanitizer. Exits non-zero on any failure (of any step).
#   JOBS=n        parallel build and test jobs (default: the number of cores)
#   CI=true       plain output without colour (also when stdout is not a terminal)
#   TL_ASAN=0     leave out the sanitizer build and its tests (default 1: they run)
# Every test runs even after a failure; the end lists the durations of each step, the failed tests
# and their screenshots.
#   extra args    passed to both ctest runs, e.g. ./tests/run.sh -R core. or -L browser (the sanitizer
#                 run has no browser or fuzz tests, so a filter that matches none there is fine)
# A test that sets no TIMEOUT of its own is stopped after 600 s (a hang must not eat the CI budget).
# Screenshots of failed browser tests: build/e2e-artifacts/ (emptied at the start of each run).
#
# Steps (each with its own line in the durations at the end):
#   bootstrap, wasm build, native build   tools/bootstrap.sh, tools/build.sh wasm / native
#   asan build     tools/build.sh asan: build-asan/, g++ -fsanitize=address,undefined
#                  -fno-sanitize-recover=undefined -O1 -g1, only the core, the tool, tl_core_tests, tl_cli_tests
#   ctest          build/: unit (core.*), CLI (cli.*), lint, fuzz (fuzz.<name>: libFuzzer for TL_FUZZ_TIME
#                  seconds each, fuzz.<name>.regressions: replays tests/fuzz/<name>_regressions/), browser (e2e.*)
#   asan ctest     build-asan/: core.* and cli.* with leak checks on; any report fails the test
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

if [ "${CI:-}" = true ] || [ ! -t 1 ]; then
  export NO_COLOR=1 CLICOLOR=0 CLICOLOR_FORCE=0 GTEST_COLOR=no FORCE_COLOR=0 NODE_DISABLE_COLORS=1
  bold="" off=""
else
  bold=$'\e[1m' off=$'\e[0m'
fi
export JOBS="${JOBS:-$(nproc)}"

t_start=$SECONDS
timings=()
phase() {  # phase NAME COMMAND… — run one step, time it, stop the run on failure
  local name="$1"; shift
  local t0=$SECONDS rc=0
  echo "${bold}==> ${name}${off}"
  "$@" || rc=$?
  timings+=("$(printf '%-16s %5d s' "$name" $((SECONDS - t0)))")
  if [ "$rc" -ne 0 ]; then
    echo "${bold}tests/run.sh: FAILED in step \"${name}\" (exit ${rc})${off}" >&2
    printf '  %s\n' "${timings[@]}" >&2
    exit "$rc"
  fi
}

phase bootstrap    ./tools/bootstrap.sh
echo "tools: node $(node --version), emscripten $(dpkg-query -W -f='${Version}' emscripten 2>/dev/null)," \
     "$(g++ --version | head -1), $(/usr/bin/chromium --version 2>/dev/null | head -1), $(nproc) cores"
phase "wasm build"   ./tools/build.sh wasm
phase "native build" ./tools/build.sh native
asan="${TL_ASAN:-1}"
if [ "$asan" != 0 ]; then phase "asan build" ./tools/build.sh asan; fi

artifacts="$root/build/e2e-artifacts"
rm -rf "$artifacts"
rc=0
echo "${bold}==> ctest${off}"
t0=$SECONDS
ctest --test-dir build --output-on-failure --no-tests=error --timeout 600 -j "$JOBS" "$@" || rc=$?
timings+=("$(printf '%-16s %5d s' ctest $((SECONDS - t0)))")

asan_rc=0
if [ "$asan" != 0 ]; then
  echo "${bold}==> asan ctest${off}"
  t0=$SECONDS
  # a sanitizer report ends the program with a non-zero exit: the test fails, the report is its output
  ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure --no-tests=ignore --timeout 600 -j "$JOBS" "$@" || asan_rc=$?
  timings+=("$(printf '%-16s %5d s' "asan ctest" $((SECONDS - t0)))")
fi

echo "${bold}==> durations${off}"
printf '  %s\n' "${timings[@]}" "$(printf '%-16s %5d s' total $((SECONDS - t_start)))"
if [ "$asan_rc" -ne 0 ]; then
  echo "failed tests under the sanitizers (build-asan/):"
  if [ -f build-asan/Testing/Temporary/LastTestsFailed.log ]; then
    sed 's/^[0-9]*:/  /' build-asan/Testing/Temporary/LastTestsFailed.log
  fi
  echo "${bold}tests/run.sh: FAILED (asan ctest exit ${asan_rc})${off}" >&2
  [ "$rc" -ne 0 ] || exit "$asan_rc"
fi
if [ "$rc" -ne 0 ]; then
  if [ -f build/Testing/Temporary/LastTestsFailed.log ]; then
    echo "failed tests:"
    sed 's/^[0-9]*:/  /' build/Testing/Temporary/LastTestsFailed.log
  fi
  if [ -d "$artifacts" ]; then
    echo "screenshots of failed browser tests:"
    find "$artifacts" -type f | sed 's/^/  /'
  fi
  echo "${bold}tests/run.sh: FAILED (ctest exit ${rc})${off}" >&2
  exit "$rc"
fi
echo "${bold}tests/run.sh: all tests passed${off}"
