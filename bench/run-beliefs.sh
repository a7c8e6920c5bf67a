#!/usr/bin/env bash
# Whole-process timing of planning with beliefs (HATP perspective taking) against planning without them
# (--no-beliefs) on the Airbus problems that give the human a belief state. Builds Release in build-release/
# (another folder with SAPHARI_BUILD_DIR=...), runs each case REPEAT times (default 5) and prints the median
# wall time, the peak resident memory and the plan's communication actions.
# Usage: bench/run-beliefs.sh [REPEAT]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SAPHARI_BUILD_DIR:-build-release}
repeat=${1:-5}
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSAPHARI_BUILD_TESTS=OFF >&2
cmake --build "$build" -j2 --target hatp-plan >&2
planner="$build/apps/hatp-plan/hatp-plan"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
printf '%-28s %-8s %-12s %10s %10s %8s %s\n' problem mode beliefs "median_s" "peak_MiB" actions communication
for problem in problems/airbus/p1-beliefs.hddl problems/airbus/p3-beliefs.hddl; do
  for mode in first optimal; do
    for beliefs in with --no-beliefs; do
      flag=$([ "$beliefs" = with ] && echo "" || echo "--no-beliefs")
      times=()
      peak=0
      for _ in $(seq "$repeat"); do
        # shellcheck disable=SC2086  # the flag is one word or none
        /usr/bin/time -f '%e %M' -o "$out/time" "$planner" domains/airbus/domain.hddl "$problem" --mode "$mode" \
          $flag -q -o "$out/plan"
        read -r seconds kib < "$out/time"
        times+=("$seconds")
        peak=$(( kib > peak ? kib : peak ))
      done
      median=$(printf '%s\n' "${times[@]}" | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}')
      actions=$(grep -c '^action ' "$out/plan")
      communication=$(grep -cE '^action [0-9]+ (inform|point) ' "$out/plan" || true)
      printf '%-28s %-8s %-12s %10s %10.1f %8s %s\n' "$(basename "$problem")" "$mode" "$beliefs" "$median" \
        "$(echo "$peak / 1024" | bc -l)" "$actions" "$communication"
    done
  done
done
