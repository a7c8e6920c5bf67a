#!/usr/bin/env bash
# Installs what is missing, builds saphari with warnings as errors, checks formatting and runs every test.
# Usage: scripts/test.sh [BUILD_DIR]          (default: build-test)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-test}

bash scripts/install-deps.sh

# Formatting is part of the contract: a file clang-format would change fails the run.
unformatted=$(git ls-files '*.cpp' '*.hpp' 2>/dev/null | xargs -r clang-format --dry-run 2>&1 | grep -c 'warning:' || true)
if [ "${unformatted:-0}" != "0" ]; then
  git ls-files '*.cpp' '*.hpp' | xargs -r clang-format --dry-run 2>&1 | grep 'warning:' | head -20
  echo "test.sh: clang-format would change $unformatted places: run clang-format -i on them" >&2
  exit 1
fi

cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSAPHARI_WERROR=ON -DSAPHARI_BUILD_BENCH=ON
cmake --build "$build" -j2
ctest --test-dir "$build" -j2 --output-on-failure --timeout 600
