#!/usr/bin/env bash
# Installs what is missing, builds saphari and runs the main job on the Airbus co-working case:
# hatp-plan plans the three-slot problem for the robot and the human (the plan of least cost, proven), and the
# plan is validated.
# Usage: scripts/demo.sh [OUTPUT_DIR]         (default: out/demo)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
build=build-release

bash scripts/install-deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSAPHARI_BUILD_TESTS=OFF -DSAPHARI_BUILD_BENCH=OFF > /dev/null
cmake --build "$build" -j2 --target hatp-plan > /dev/null
mkdir -p "$out"
planner="$build/apps/hatp-plan/hatp-plan"

domain=domains/airbus/domain.hddl
problem=problems/airbus/p3.hddl
echo "== hatp-plan: the Airbus co-working case, three slots ($problem), the plan of least cost"
"$planner" "$domain" "$problem" --mode optimal --timeout 60 -v -o "$out/airbus-p3.plan"
"$planner" "$domain" "$problem" --mode optimal --timeout 60 --format ipc -o "$out/airbus-p3.ipc.plan" -q
"$planner" "$domain" "$problem" --validate "$out/airbus-p3.plan"
echo
echo "== cost, penalties and the two streams ($out/airbus-p3.plan):"
grep -E '^(cost|action-cost|penalty|makespan|optimality|stream) ' "$out/airbus-p3.plan" | sed 's/^/  /'
echo
echo "== the actions, with their schedule and the other agent's actions each waits for (after=):"
grep '^action ' "$out/airbus-p3.plan" | sed 's/^action /  /'
echo
echo "Plan files: $out/airbus-p3.plan (saphari format), $out/airbus-p3.ipc.plan (IPC format)."
