#!/usr/bin/env bash
# Installs the Debian 12 packages Tumble needs, only those missing. Idempotent.
set -euo pipefail
PKGS=(build-essential cmake pkg-config
      libbullet-dev libbullet-extras-dev libeigen3-dev libassimp-dev
      libosmesa6-dev libpng-dev libgtest-dev libgmock-dev
      libyaml-cpp-dev nlohmann-json3-dev libcli11-dev
      libcairo2-dev libomp-14-dev)
# (libomp-14-dev: LLVM's OpenMP runtime, which the GCC build links in place of libgomp; see
# TUMBLE_OPENMP_RUNTIME in CMakeLists.txt.)
# --check: also clang with its sanitizer and libFuzzer runtimes, for the sanitized test suite
# and the fuzz targets (scripts/check-sanitized.sh, called by scripts/test.sh).
if [ "${1:-}" = "--check" ]; then
  PKGS+=(clang-14 libclang-rt-14-dev)
fi
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "install-deps: installing ${missing[*]}" >&2
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "install-deps: all packages present" >&2
fi
