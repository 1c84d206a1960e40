#!/usr/bin/env bash
# Line and region coverage of what the fuzzers reached (doc/reliability.md): builds the fuzz
# targets with clang's source-based coverage (the `fuzz-coverage` preset, no sanitizers, in
# build-coverage/), replays each target's corpus through it once (no mutation: -runs=0 runs every
# file of the folders given), merges the profiles and prints llvm-cov's report for vdem's own
# sources (framework/, verification/harness/, verification/cases/, fuzz/ excluded).
#   tools/fuzz_coverage.sh [CORPUS_ROOT]
# CORPUS_ROOT holds one folder per target (default build-fuzz/fuzz/found, what tools/fuzz.sh and
# a long run add); the seeds (build-coverage/fuzz/corpus/TARGET) are always replayed too.
# Writes build-coverage/coverage/TARGET.txt (per file) and prints each target's TOTAL line.
set -euo pipefail
cd "$(dirname "$0")/.."
found="${1:-build-fuzz/fuzz/found}"
cmake --preset fuzz-coverage >/dev/null
cmake --build --preset fuzz-coverage
dir=build-coverage/fuzz
out=build-coverage/coverage
rm -rf "$out"
mkdir -p "$out"
llvm_profdata=$(command -v llvm-profdata || command -v llvm-profdata-14)
llvm_cov=$(command -v llvm-cov || command -v llvm-cov-14)
for t in fuzz_scene fuzz_case_config fuzz_particle_file; do
  folders=("$dir/corpus/$t")
  if [ -d "$found/$t" ]; then folders+=("$found/$t"); fi
  inputs=$(find "${folders[@]}" -type f | wc -l)
  # %p: one profile per process (libFuzzer runs the inputs in one process, -runs=0).
  LLVM_PROFILE_FILE="$out/$t-%p.profraw" "$dir/$t" -runs=0 -timeout=60 -rss_limit_mb=4096 \
    "${folders[@]}" >"$out/$t.log" 2>&1 || {
    tail -n 30 "$out/$t.log"
    echo "fuzz_coverage.sh: replaying $t's corpus failed (log: $out/$t.log)" >&2
    exit 1
  }
  "$llvm_profdata" merge -sparse "$out/$t"-*.profraw -o "$out/$t.profdata"
  "$llvm_cov" report "$dir/$t" -instr-profile="$out/$t.profdata" \
    -ignore-filename-regex='(^/usr/|/fuzz/|/_deps/)' >"$out/$t.txt"
  echo "fuzz_coverage.sh: $t, $inputs inputs replayed"
  head -n 1 "$out/$t.txt"
  grep '^TOTAL' "$out/$t.txt"
done
echo "fuzz_coverage.sh: per-file reports in $out/"
