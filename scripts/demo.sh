#!/usr/bin/env bash
# Installs what is missing, builds saphari and runs the main job on the Airbus co-working case:
# hatp-plan plans the three-slot problem for the robot and the human (the plan of least cost, proven), and the
# plan is validated. Then the executive runs the two-slot case with a human who walks away when the robot
# holds the glue bottle out (the seed's handover -> place, Figure 15): hatp-plan plans it, wm-run executes it,
# trace-replay checks the trace and says what happened. Last, the seed's section 3: hatp-plan plans the two
# carry tasks, wm-run executes both plans at once under attention over 10 random layouts, and trace-replay
# prints the decision metrics (Figures 6-7). Last, the dialogue: dialogue-solve solves the Airbus dialogue into a
# policy and simulates it, and wm-run runs the case where a clarification question leads to the right task.
# Then perspective taking: a human who does not know where the glue bottle is, told (plan and executive with
# beliefs) and untold (--no-beliefs: it looks in vain and the executive recovers by replanning).
# Usage: scripts/demo.sh [OUTPUT_DIR]         (default: out/demo)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-out/demo}
build=build-release

bash scripts/install-deps.sh
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DSAPHARI_BUILD_TESTS=OFF -DSAPHARI_BUILD_BENCH=OFF > /dev/null
cmake --build "$build" -j2 --target hatp-plan wm-run trace-replay dialogue-solve > /dev/null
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

echo
echo "== the Airbus case executed: two slots, the human walks away from the hand-over (problems/airbus/p2.hddl)"
"$planner" "$domain" problems/airbus/p2.hddl --mode optimal --timeout 60 -q -o "$out/airbus-p2.plan"
"$build/apps/wm-run/wm-run" --ltm domains/airbus/ltm.pl --domain "$domain" --problem problems/airbus/p2.hddl \
  --plan "$out/airbus-p2.plan" --world problems/airbus/p2-handover-to-place.world.toml \
  --config domains/airbus/executive.toml --seed 1 -o "$out/airbus-p2.trace"
"$build/apps/trace-replay/trace-replay" check "$out/airbus-p2.trace"
"$build/apps/trace-replay/trace-replay" summary "$out/airbus-p2.trace"
echo "== trace-replay plot: 1/e and mu of the hand-over and the place over time, as the seed's Figure 15"
"$build/apps/trace-replay/trace-replay" plot "$out/airbus-p2.trace" --match 'handover*' --match 'place*' \
  -o "$out/airbus-p2-handover-to-place.svg"
echo "  $out/airbus-p2-handover-to-place.svg"

echo
echo "== wm-run: the seed's section 3, two four-action plans executed at once by attention, 10 random layouts"
pcp=domains/pick-carry-place
for colour in red blue; do
  "$planner" "$pcp/domain.hddl" "problems/pick-carry-place/$colour.hddl" --mode optimal -q -o "$out/$colour.plan"
done
"$build/apps/wm-run/wm-run" --ltm "$pcp/ltm.pl" --plan "$out/red.plan" --plan "$out/blue.plan" \
  --world "$pcp/world.toml" --config "$pcp/executive.toml" --trials 10 --seed 1 -o "$out/multiple-plans.trace"
trace_replay="$build/apps/trace-replay/trace-replay"
"$trace_replay" check "$out/multiple-plans.trace"
echo
echo "== trace-replay metrics: the executive's choices against the least total path (the seed: accuracy 0.9439)"
"$trace_replay" metrics "$out/multiple-plans.trace"

echo
echo "== dialogue-solve: the Airbus dialogue (domains/airbus/dialogue.toml) solved into a policy, then simulated"
solver="$build/apps/dialogue-solve/dialogue-solve"
dialogue=domains/airbus/dialogue.toml
# A trial budget rather than a time limit: the same policy on every machine (exit 20: the budget was reached).
"$solver" solve "$dialogue" --precision 0 --max-trials 200 -o "$out/airbus-dialogue.policy" || [ "$?" = 20 ]
"$solver" simulate "$dialogue" "$out/airbus-dialogue.policy" --runs 2000 --seed 1 -o "$out/airbus-dialogue.simulation"
"$solver" graph "$dialogue" "$out/airbus-dialogue.policy" -o "$out/airbus-dialogue.dot"
echo
echo "== wm-run --policy: unclear speech, a clarification question, the right task (problems/airbus/dialogue-clarify)"
"$build/apps/wm-run/wm-run" --ltm domains/airbus/ltm.pl --config domains/airbus/executive.toml \
  --dialogue "$dialogue" --policy "$out/airbus-dialogue.policy" \
  --world problems/airbus/dialogue-clarify.world.toml --seed 1 -o "$out/airbus-dialogue.trace"
"$trace_replay" check "$out/airbus-dialogue.trace"
"$trace_replay" summary "$out/airbus-dialogue.trace"

echo
echo "== perspective taking: the human believes the glue bottle is on the table; it is on the shelf (p1-beliefs)"
"$planner" "$domain" problems/airbus/p1-beliefs.hddl --mode optimal -q -o "$out/airbus-p1-beliefs.plan"
"$planner" "$domain" problems/airbus/p1-beliefs.hddl --mode optimal --no-beliefs -q \
  -o "$out/airbus-p1-untold.plan"
echo "  with beliefs, the plan informs the human:"
grep '^action .* inform ' "$out/airbus-p1-beliefs.plan" | sed 's/^action /    /'
for run in beliefs untold; do
  flag=""
  if [ "$run" = untold ]; then flag=--no-beliefs; fi
  echo "  wm-run ${flag:-with perspective taking}:"
  # shellcheck disable=SC2086  # the flag is one word or none
  "$build/apps/wm-run/wm-run" --ltm domains/airbus/ltm.pl --domain "$domain" --problem problems/airbus/p1-beliefs.hddl \
    --plan "$out/airbus-p1-$run.plan" --world problems/airbus/p1-beliefs.world.toml \
    --config domains/airbus/executive.toml --seed 1 $flag -o "$out/airbus-p1-$run.trace"
  "$trace_replay" summary "$out/airbus-p1-$run.trace" | sed 's/^/    /'
done

echo
echo "Traces: $out/airbus-p2.trace, $out/multiple-plans.trace, $out/airbus-dialogue.trace,"
echo "$out/airbus-p1-beliefs.trace, $out/airbus-p1-untold.trace (JSON Lines;"
echo "man -l man/saphari-formats.5). Policy: $out/airbus-dialogue.policy, its graph $out/airbus-dialogue.dot."
