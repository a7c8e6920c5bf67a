#!/usr/bin/env bash
# Builds hatp-plan and hddl-suite in Release (build-release/, or $SAPHARI_BUILD_DIR) and runs the suite with the
# arguments given, e.g. `bench/run-hddl-benchmarks.sh --timeout 20 --csv hddl.csv`. Build output goes to stderr,
# so standard output is the suite's report alone. See bench/README.md.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${SAPHARI_BUILD_DIR:-build-release}"
case "$build_dir" in
  /*) ;;
  *) build_dir="$root/$build_dir" ;;
esac

# No `cd`: relative paths among the arguments (--csv, --benchmarks) stay relative to the caller's directory.
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE=Release -DSAPHARI_BUILD_TESTS=OFF -DSAPHARI_BUILD_BENCH=ON >&2
make -C "$build_dir" -j2 hatp-plan hddl-suite >&2
exec "$build_dir/bench/hddl-suite" "$@"
