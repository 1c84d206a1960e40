#!/usr/bin/env bash
# Installs the Debian 12 packages vdem needs that are not installed yet (sudo where not root).
# tools/install-deps.sh --bench adds what the benchmarks run against (LAMMPS).
set -euo pipefail

packages=(
  cmake g++ make            # build
  libeigen3-dev             # linear algebra
  libyaml-cpp-dev           # scene and case files
  libfmt-dev                # formatting (g++ 12 has no std::format)
  libcli11-dev              # command-line parsing
  libhdf5-dev               # checkpoints (HDF5's C++ API: H5Cpp.h, libhdf5_cpp)
  libgtest-dev              # unit tests
  libbenchmark-dev          # micro-benchmarks
  python3-matplotlib        # plots
  paraview-dev              # VTK (ParaView's build of it) for writing .vtp/.pvd
  paraview python3-paraview # ParaView and pvbatch, to open and render what we write
  xvfb xauth                # headless rendering: xvfb-run pvbatch ...
  clang libclang-rt-14-dev  # the sanitize and fuzz presets: ASan, UBSan (float-cast-overflow), libFuzzer
  libomp-14-dev             # OpenMP for clang's builds
  llvm                      # llvm-symbolizer (sanitizer stack traces), llvm-cov (fuzz coverage)
)

# --bench: also the peers the benchmarks race (LAMMPS, with MPI for 2 ranks).
if [ "${1:-}" = "--bench" ]; then
  packages+=(lammps openmpi-bin)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: everything is installed"
  exit 0
fi
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
$sudo apt-get update -qq
# Debian's libvtk9-dev cannot be installed beside python3-paraview (its python3-vtk9
# conflicts); vdem builds against the VTK that paraview-dev ships instead.
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
