#!/usr/bin/env bash
# tools/fuzz.sh [BUILD_DIR] [SECONDS]: runs every libFuzzer target of a fuzz build (cmake
# --workflow --preset fuzz, or the clang preset) for SECONDS (default 60), all four at once,
# the way CI does. Fails on any crash,
# leak, undefined behaviour (UBSan aborts), an input slower than 10 s (libFuzzer's -timeout) or
# a run that does not end (timeout below). The corpora start from the project's own scenes,
# the bad scenes of the tests (every past crash is one of them) and fuzz/corpus/; they grow in
# BUILD_DIR/corpus, and a failing input is saved in BUILD_DIR/artifacts.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="$(cd "${1:-$root/build/fuzz}" && pwd)"
seconds="${2:-60}"
scenes="$root/chapters/06_minimal_tracer/scenes"
bad="$root/tests/ch06/bad_scenes"

seed() {  # seed TARGET FILES...: copy the seed files into the target's corpus
  local corpus="$build/corpus/$1"; shift
  mkdir -p "$corpus"
  cp "$@" "$corpus/"
}
seed fuzz_contest_scene "$scenes"/contest/*.h "$bad"/*.h "$root"/tests/ch06/good_scenes/*.h
seed fuzz_json_scene "$scenes"/*.json "$bad"/*.json "$root"/chapters/07_more_primitives/scenes/*.json "$root"/tests/ch07/bad_scenes/*.json
seed fuzz_command_line "$root"/fuzz/corpus/command_line/*
seed fuzz_obj "$root"/chapters/09_acceleration/scenes/models/*.obj "$root"/tests/ch09/bad_objs/*.obj
mkdir -p "$build/artifacts"

targets="fuzz_contest_scene fuzz_json_scene fuzz_command_line fuzz_obj"
# All at once: on a 2-core machine four targets share the cores for SECONDS of wall time.
for target in $targets; do
  # -seed fixes the mutation sequence; -timeout makes one slow input a failure; the outer
  # timeout catches a hang that libFuzzer itself cannot interrupt.
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    timeout --kill-after=10 $((seconds + 60)) "$build/fuzz/$target" "$build/corpus/$target" \
    -seed=1 -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=16384 \
    -print_final_stats=1 -artifact_prefix="$build/artifacts/$target-" >"$build/$target.log" 2>&1 &
  eval "pid_$target=$!"
done
status=0
for target in $targets; do
  log="$build/$target.log"
  rc=0
  eval "wait \$pid_$target" || rc=$?
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  if [ "$rc" -eq 0 ]; then
    printf '%-20s ok: %s inputs in %s s (%s per second), corpus %s files\n' "$target" "${runs:-?}" "$seconds" \
      "${rate:-?}" "$(ls "$build/corpus/$target" | wc -l)"
  else
    status=1
    printf '%-20s FAILED (exit %s); the input is in %s, the log in %s:\n' "$target" "$rc" "$build/artifacts" "$log"
    grep -E 'ERROR|fuzz:|SUMMARY|Test unit written|runtime error|timeout' "$log" | head -20
  fi
done
exit $status
