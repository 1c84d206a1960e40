#!/usr/bin/env bash
# Installs the Debian 12 packages vdem needs that are not installed yet (sudo where not root).
set -euo pipefail

packages=(
  cmake g++ make            # build
  libeigen3-dev             # linear algebra
  libyaml-cpp-dev           # scene and case files
  libfmt-dev                # formatting (g++ 12 has no std::format)
  libcli11-dev              # command-line parsing
  libgtest-dev              # unit tests
  python3-matplotlib        # plots
)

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
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
