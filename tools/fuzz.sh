#!/usr/bin/env bash
# Runs the libFuzzer targets of fuzz/ (doc/reliability.md), each for SECONDS (default 20), from
# the seed corpus the `fuzz` build copies from data/, tests/data/ and the case folders.
#   tools/fuzz.sh [SECONDS] [TARGET...]     e.g. tools/fuzz.sh 1500 fuzz_scene
# Builds with the `fuzz` preset first (FUZZ_BUILD=0 skips that). Exits non-zero on the first
# crash, sanitizer report, leak, timeout (an input running more than 10 s) or out-of-memory
# (2 GiB); the input is kept as build-fuzz/fuzz/artifacts/TARGET-crash-... (or leak-, timeout-,
# oom-). New inputs that reach new code go to build-fuzz/fuzz/found/TARGET/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-20}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(fuzz_scene fuzz_case_config fuzz_particle_file); fi

if [ "${FUZZ_BUILD:-1}" != 0 ]; then
  cmake --preset fuzz >/dev/null
  cmake --build --preset fuzz
fi
dir=build-fuzz/fuzz
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:halt_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
for t in "${targets[@]}"; do
  mkdir -p "$dir/found/$t" "$dir/artifacts"
  args=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=4096
        -print_final_stats=1 -artifact_prefix="$dir/artifacts/$t-")
  if [ "$t" = fuzz_scene ]; then args+=(-dict=fuzz/scene.dict); fi
  echo "fuzz.sh: $t for $seconds s"
  # found/ first: libFuzzer adds new inputs to the first folder and only reads the seeds.
  if ! "$dir/$t" "${args[@]}" "$dir/found/$t" "$dir/corpus/$t" 2>"$dir/$t.log"; then
    tail -n 60 "$dir/$t.log"
    echo "fuzz.sh: $t FAILED (log: $dir/$t.log, input: $dir/artifacts/)" >&2
    exit 1
  fi
  grep -E "^#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb" "$dir/$t.log" || true
done
echo "fuzz.sh: no crash, leak or timeout in ${targets[*]}"
