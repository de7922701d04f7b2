#!/usr/bin/env bash
# Installs every Debian 12 package csf needs to build, test and benchmark. Idempotent: when
# everything is already installed it changes nothing; otherwise it runs `apt-get update` first.
# Run as root, or as a user with sudo.
set -euo pipefail

packages=(
  # toolchain
  g++ cmake ninja-build pkg-config git ccache
  # kernel and command line
  libeigen3-dev libspdlog-dev libfmt-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev
  # behavior-network language
  tao-pegtl-dev
  # simulator
  libbox2d-dev
  # potential fields and their geometry (CGAL), paths (OMPL checked with FCL; OMPL's CMake
  # config links boost_serialization, boost_filesystem and boost_system without depending on
  # their -dev packages)
  libcgal-dev libompl-dev libfcl-dev libccd-dev
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  # pictures of the simulated world (PNG and SVG)
  libcairo2-dev
  # tests, property tests, benchmarks, fuzzing (clang with libFuzzer's runtime)
  googletest libgtest-dev libgmock-dev libbenchmark-dev librapidcheck-dev clang libclang-rt-14-dev
)

if [ "$(id -u)" -eq 0 ]; then
  as_root=()
elif command -v sudo >/dev/null 2>&1; then
  as_root=(sudo)
else
  echo "setup: installing packages needs root; run as root or install sudo" >&2
  exit 2
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages are installed"
  exit 0
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" apt-get update -q
"${as_root[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
