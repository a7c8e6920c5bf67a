#!/usr/bin/env bash
# Builds saphari with AddressSanitizer and UndefinedBehaviorSanitizer and runs every test under them: a memory
# error, a leak or undefined behaviour anywhere fails the run. CI runs it after scripts/test.sh.
# Usage: scripts/test-sanitized.sh [BUILD_DIR]          (default: build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build-asan}

bash scripts/install-deps.sh

# Warnings are errors in scripts/test.sh's build; here GCC's flow analysis, confused by the instrumentation, warns
# of "maybe uninitialized" members inside the standard library, so warnings stay warnings.
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSAPHARI_SANITIZE=ON -DSAPHARI_WERROR=OFF \
  -DSAPHARI_BUILD_BENCH=OFF
cmake --build "$build" -j2
# Every finding stops the process with a report; the tools' own exit statuses stay what the tests expect
# otherwise. The leaks that are not saphari's (SWI-Prolog's, GMP's: kept for the life of the process) are
# suppressed where the engine is embedded (lib/ltm/src/memory.cpp, __lsan_default_suppressions).
export ASAN_OPTIONS="abort_on_error=0:halt_on_error=1:exitcode=86:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=87"
ctest --test-dir "$build" -j2 --output-on-failure --timeout 900
