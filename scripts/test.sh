#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (CTest + GoogleTest); then the same
# suite under AddressSanitizer + UndefinedBehaviorSanitizer and a short run of every fuzz
# target (scripts/check-sanitized.sh). TUMBLE_SANITIZED=0 skips the second pass (a quick
# local run); CI (.ci/run) runs both.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh --check
bash scripts/build.sh
(
  cd "${BUILD_DIR:-build}"
  ctest --output-on-failure -j"${JOBS:-$(nproc)}" --timeout 600
)
if [ "${TUMBLE_SANITIZED:-1}" != 0 ]; then
  bash scripts/check-sanitized.sh
fi
