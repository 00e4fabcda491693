#!/usr/bin/env bash
# Builds the libFuzzer targets (in the sanitizer build, build-asan/) and runs
# each for a short fixed time from its seed corpus (tests/fuzz/corpus/<loader>
# plus the matching files of samples/; for points the Teh-Chin curves of
# ../shared/data/tehchin_curves when present). Any crash, leak, timeout or
# out-of-memory fails the script; the failing input is kept in build-asan/fuzz-artifacts/.
# Usage: cmake/scripts/run-fuzz-smoke.sh [seconds per target, default 20]
set -euo pipefail
cd "$(dirname "$0")/../.."
SECONDS_EACH="${1:-${GW_FUZZ_SECONDS:-20}}"
BUILD_DIR="${GW_ASAN_BUILD_DIR:-build-asan}"
if ! command -v clang++ >/dev/null; then
  echo "run-fuzz-smoke: clang++ is not installed (cmake/scripts/setup-deps.sh installs it)" >&2
  exit 1
fi
targets=(image scene calibration session parameters points execution)
bash cmake/scripts/build-sanitized.sh "${targets[@]/#/gw_fuzz_}"
export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
work="$BUILD_DIR/fuzz-corpus"
artifacts="$BUILD_DIR/fuzz-artifacts"
mkdir -p "$artifacts"
export TMPDIR="$BUILD_DIR/fuzz-tmp"
mkdir -p "$TMPDIR"
# One target per core at a time (GW_FUZZ_JOBS, default nproc): each still fuzzes for
# SECONDS_EACH on a core of its own, and the smoke run takes ceil(7 / jobs) x SECONDS_EACH.
jobs="${GW_FUZZ_JOBS:-$(nproc)}"
logs="$BUILD_DIR/fuzz-logs"
rm -rf "$logs"
mkdir -p "$logs"
fuzz_one() {
  local t=$1
  # A fresh copy: the fuzzer adds inputs to its corpus folder.
  rm -rf "${work:?}/$t"
  mkdir -p "$work/$t"
  cp tests/fuzz/corpus/"$t"/* "$work/$t"/
  case "$t" in
    image) cp samples/images/*.png samples/images/*.jpg "$work/$t"/ ;;
    scene) cp samples/scenes/*.json "$work/$t"/ ;;
    points) if compgen -G "../shared/data/tehchin_curves/*.dat" >/dev/null; then
        cp ../shared/data/tehchin_curves/*.dat "$work/$t"/
      fi ;;
  esac
  # The progress lines are filtered out; the fuzzer's own exit status decides.
  # -timeout=30: one input may take ~10 s under ASan + coverage (the grasp search on a
  # jagged 218x30 object, every compatible pair refined); 30 s is a hang.
  # -malloc_limit_mb=256: no input of at most 4 KB may make one allocation that large.
  set +e
  "$BUILD_DIR/tests/fuzz/gw_fuzz_$t" "$work/$t" -max_total_time="$SECONDS_EACH" -max_len=4096 \
    -timeout=30 -rss_limit_mb=2048 -malloc_limit_mb=256 -print_final_stats=1 -artifact_prefix="$artifacts/$t-" 2>&1 |
    grep -vE '^#[0-9]+ +(NEW|REDUCE|pulse)' >"$logs/$t.log"
  echo "${PIPESTATUS[0]}" >"$logs/$t.status"
}
running=0
for t in "${targets[@]}"; do
  if [ "$running" -ge "$jobs" ]; then
    wait -n
    running=$((running - 1))
  fi
  fuzz_one "$t" &
  running=$((running + 1))
done
wait
failed=()
for t in "${targets[@]}"; do
  echo "== gw_fuzz_$t: ${SECONDS_EACH} s"
  cat "$logs/$t.log"
  [ "$(cat "$logs/$t.status" 2>/dev/null)" = 0 ] || failed+=("gw_fuzz_$t (exit $(cat "$logs/$t.status" 2>/dev/null || echo none))")
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "run-fuzz-smoke: failed: ${failed[*]}; inputs in $artifacts/" >&2
  exit 1
fi
echo "run-fuzz-smoke: ${#targets[@]} targets, ${SECONDS_EACH} s each, no finding"
