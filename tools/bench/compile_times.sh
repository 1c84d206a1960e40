#!/usr/bin/env bash
# Wall time to compile the translation units that instantiate the engines, in one or more build
# folders (Makefile generator), one after the other on one job:
#   tools/bench/compile_times.sh build [OTHER_BUILD ...]
# Each object is deleted and rebuilt alone; the figure is the wall time of that make call.
set -euo pipefail
objects=(
  "verification cases/dem02_bouncing_particle/dem02.cpp.o"
  "apps vdem.cpp.o"
  "framework simulation/simulation.cpp.o"
  "framework core/simulation.cpp.o" # the same unit before the framework's reshape
)
for build in "$@"; do
  for entry in "${objects[@]}"; do
    read -r dir obj <<<"$entry"
    [ -f "$build/$dir/Makefile" ] || continue
    ls "$build/$dir"/CMakeFiles/*/"$obj" >/dev/null 2>&1 || continue # not in this build
    rm -f "$build/$dir"/CMakeFiles/*/"$obj"
    start=$(date +%s.%N)
    make -s -C "$build/$dir" "$obj" >/dev/null
    end=$(date +%s.%N)
    printf '%-40s %-45s %6.1f s\n' "$build" "$obj" "$(echo "$end - $start" | bc)"
  done
  printf '%-40s %-45s %s\n' "$build" "size apps/vdem (text bytes)" "$(size "$build/apps/vdem" | awk 'NR==2{print $1}')"
done
