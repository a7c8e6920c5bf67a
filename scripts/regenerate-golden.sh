#!/usr/bin/env bash
# Rewrites the golden plans of tests/golden/plans.cmake with the planner of a build directory (default build/).
# Review `git diff tests/golden` before committing: a golden file changes only when the output should.
set -euo pipefail
cd "$(dirname "$0")/.."
planner="${1:-build}/apps/hatp-plan/hatp-plan"
[ -x "$planner" ] || { echo "regenerate-golden: no planner at $planner (build it first)" >&2; exit 31; }
grep -o '"[^"]*|[^"]*"' tests/golden/plans.cmake | tr -d '"' | while IFS='|' read -r name domain problem flags; do
  # shellcheck disable=SC2086  # the flags are words
  "$planner" "$domain" "$problem" $flags -q -o "tests/golden/plans/$name.plan"
  echo "tests/golden/plans/$name.plan"
done
executive="${1:-build}/apps/wm-run/wm-run"
[ -x "$executive" ] || { echo "regenerate-golden: no wm-run at $executive (build it first)" >&2; exit 31; }
grep -o '"[^"]*|[^"]*"' tests/golden/traces.cmake | tr -d '"' | while IFS='|' read -r name flags status; do
  # shellcheck disable=SC2086  # the flags are words
  "$executive" $flags -q -o "traces/$name.trace" || [ "$?" = "${status:-0}" ]
  echo "traces/$name.trace"
done
