#!/usr/bin/env bash
# Time to compile the translation units that instantiate the engines, in one or more build
# folders (Makefile generator), one after the other on one job:
#   tools/bench/compile_times.sh build [OTHER_BUILD ...]
# Each object is deleted and rebuilt alone; the figures are the wall time of that make call and
# the processor time (user + system) it took, which moves less than wall time with the load of
# other processes on a shared machine. ccache is bypassed (CCACHE_DISABLE), so each unit really
# compiles.
set -euo pipefail
export CCACHE_DISABLE=1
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
    cpu=$( { /usr/bin/time -f '%U %S %e' make -s -C "$build/$dir" "$obj" >/dev/null; } 2>&1 | tail -n 1)
    read -r user sys wall <<<"$cpu"
    printf '%-40s %-45s wall %6.1f s, cpu %6.1f s\n' "$build" "$obj" "$wall" "$(echo "$user + $sys" | bc)"
  done
  printf '%-40s %-45s %s\n' "$build" "size apps/vdem (text bytes)" "$(size "$build/apps/vdem" | awk 'NR==2{print $1}')"
done
