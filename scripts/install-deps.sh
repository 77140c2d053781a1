#!/usr/bin/env bash
# Installs what fasc needs to build, test and benchmark (bench/run: python3, GNU time, and clips,
# the peer it is measured against; tests/fuzz/run: clang and its libFuzzer; the simulator's
# picture test: rsvg-convert; the package test: pkg-config), from Debian 12's packages.
# Idempotent: a second run installs nothing and takes a second. Run as root (or with sudo available).
set -euo pipefail

packages=(
  antlr4 libantlr4-runtime-dev libfmt-dev libboost-dev doctest-dev libcli11-dev
  nlohmann-json3-dev cmake ninja-build g++ ccache python3 clips time
  clang libclang-rt-14-dev librsvg2-bin pkgconf
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
