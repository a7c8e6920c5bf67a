#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ with clang and runs each one, in turn, for SECONDS_PER_TARGET.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [BUILD_DIR]      # defaults: 30 s, build-fuzz
#
# The seed corpora are made at every run from the repository's own files (and ../shared/benchmarks when it is
# there) under a scratch folder, $SAPHARI_FUZZ_WORK (default /tmp/saphari-fuzz), which also keeps what the
# fuzzers add, so that a second run goes on where the first stopped. Prints, per target, the executions and
# executions per second; exits 1 when a target found a crash, a timeout, a leak or an out-of-memory, naming the
# input that reproduces it (rerun it with `BUILD_DIR/fuzz/TARGET_fuzz FILE`). One fuzzer runs at a time.
#
# Environment: SAPHARI_FUZZ_TARGETS (space-separated names, default all), SAPHARI_FUZZ_BUILD_JOBS (default 1),
# SAPHARI_SHARED_BENCHMARKS (default ../shared/benchmarks beside the repository).
set -euo pipefail

seconds=${1:-30}
root=$(cd "$(dirname "$0")/.." && pwd)
build=${2:-$root/build-fuzz}
work=${SAPHARI_FUZZ_WORK:-/tmp/saphari-fuzz}
shared=${SAPHARI_SHARED_BENCHMARKS:-$root/../shared/benchmarks}
jobs=${SAPHARI_FUZZ_BUILD_JOBS:-1}
all_targets="hddl_domain hddl_problem plan world ltm ltm_term cassandra policy dialogue dialogue_task trace file_header"
targets=${SAPHARI_FUZZ_TARGETS:-$all_targets}

case $seconds in '' | *[!0-9]*) echo "fuzz.sh: SECONDS_PER_TARGET must be a whole number, not '$seconds'" >&2; exit 2 ;; esac

# The longest input each target is given: a little above the larger seeds of its format, so that the time goes
# into many small inputs rather than a few huge ones.
max_len() {
  case $1 in
    hddl_domain | hddl_problem | plan | cassandra | policy | trace) echo 32768 ;;
    world | ltm | dialogue) echo 8192 ;;
    *) echo 1024 ;;
  esac
}

# --- build ---------------------------------------------------------------------------------------------------
bash "$root/scripts/install-deps.sh" --fuzz
if [[ ! -f $build/CMakeCache.txt ]]; then
  CXX=${CXX_FUZZ:-clang++} cmake -S "$root" -B "$build" -DSAPHARI_FUZZ=ON -DSAPHARI_BUILD_TESTS=OFF \
    -DSAPHARI_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
fi
cmake --build "$build" -j "$jobs" --target saphari_fuzz_targets

# --- seed corpora ----------------------------------------------------------------------------------------------
seeds=$work/seeds
rm -rf "$seeds"
mkdir -p "$seeds" "$work/corpus" "$work/artifacts" "$work/logs"

# seed TARGET FILE...: copies each file under its content's hash (duplicates collapse).
seed() {
  local target=$1 file
  shift
  mkdir -p "$seeds/$target"
  for file in "$@"; do
    [[ -f $file ]] || continue
    cp "$file" "$seeds/$target/$(sha1sum <"$file" | cut -c1-40)"
  done
}
# seed_text TARGET TEXT: one seed from a string.
seed_text() {
  local tmp
  tmp=$(mktemp "$work/seed.XXXXXX")
  printf '%s' "$2" >"$tmp"
  seed "$1" "$tmp"
  rm -f "$tmp"
}
# repo_files PATTERN...: the repository's files matching the find -name patterns, build folders left out.
repo_files() {
  local expr=() pattern
  for pattern in "$@"; do expr+=(-o -name "$pattern"); done
  find "$root" \( -path "$root/build*" -o -path "$root/.git" \) -prune -o -type f \( -false "${expr[@]}" \) -print |
    sort
}

cd "$root"
mapfile -t hddl < <(repo_files '*.hddl')
for file in "${hddl[@]}"; do
  if grep -qi '(define *(domain' "$file"; then seed hddl_domain "$file"; else seed hddl_problem "$file"; fi
done
seed plan $(repo_files '*.plan')
seed world $(repo_files '*world*.toml')
seed ltm $(repo_files '*.pl')
seed cassandra $(repo_files '*.pomdp' '*.POMDP')
seed policy $(repo_files '*.policy')
seed dialogue $(repo_files '*dialogue*.toml') tests/bad-input/dialogue/*.toml
seed trace $(repo_files '*.trace')
# The first lines of the versioned files, and the tasks the dialogue files name.
for file in $(repo_files '*.plan' '*.policy' '*.trace'); do seed_text file_header "$(head -n 1 "$file")"; done
while IFS= read -r task; do
  seed_text dialogue_task "$task"
  seed_text ltm_term "$task"
done < <(grep -h '^task *=' $(repo_files '*.toml') | sed 's/^task *= *"\(.*\)"$/\1/' | sort -u)
for term in "gotoColor(1,2,red)" "-red.present" "take(bracket1)" "[a,'B c',\"s\",-1.5e3,X,_]" "f(g(h(x)))"; do
  seed_text ltm_term "$term"
done
for file in tests/bad-input/*/*; do
  case $file in
    *.pl) seed ltm "$file" ;;
    *.plan) seed plan "$file" ;;
    *.policy) seed policy "$file" ;;
    *.trace) seed trace "$file" ;;
    *.term) seed ltm_term "$file" ;;
  esac
done

if [[ -d $shared ]]; then
  # Each benchmark domain with its problems, as hddl_problem reads a domain before `;;;; problem`.
  while IFS= read -r domain; do
    seed hddl_domain "$domain"
    folder=$(dirname "$domain")
    case $domain in
      *-domain.hddl) problems=("${domain%-domain.hddl}.hddl") ;;
      *) mapfile -t problems < <(find "$folder" -maxdepth 1 -name '*.hddl' ! -name 'domain*.hddl' | sort | head -n 8) ;;
    esac
    for problem in "${problems[@]}"; do
      [[ -f $problem ]] || continue
      pair=$(mktemp "$work/seed.XXXXXX")
      { cat "$domain"; printf '\n;;;; problem\n'; cat "$problem"; } >"$pair"
      seed hddl_problem "$pair"
      rm -f "$pair"
    done
  done < <(find "$shared/hddl" -name '*domain*.hddl' | sort)
  seed plan $(find "$shared" -name '*.plan' | sort)
  seed cassandra $(find "$shared" \( -name '*.pomdp' -o -name '*.POMDP' \) | sort)
else
  echo "fuzz.sh: no benchmark data at $shared, seeding from the repository alone"
fi

# --- run -------------------------------------------------------------------------------------------------------
failed=0
printf '%-14s %12s %10s %8s  %s\n' target executions exec/s corpus result
for target in $targets; do
  binary=$build/fuzz/${target}_fuzz
  corpus=$work/corpus/$target
  log=$work/logs/$target.log
  mkdir -p "$corpus" "$seeds/$target"
  options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=2048
    -max_len="$(max_len "$target")" -print_final_stats=1 -artifact_prefix="$work/artifacts/$target-")
  dict=$root/fuzz/${target%%_*}.dict  # hddl_domain and hddl_problem share hddl.dict
  [[ -f $root/fuzz/$target.dict ]] && dict=$root/fuzz/$target.dict
  [[ -f $dict ]] && options+=(-dict="$dict")
  # SWI-Prolog frees atoms and clauses later, by its own collectors, so nearly every LTM input ends with more
  # blocks allocated than freed, and libFuzzer would stop after each for a whole-heap leak check (40 executions
  # a second instead of 2000). The loader's own leaks show in the sanitized test suite (LeakSanitizer at exit)
  # and in the LTM memory-growth test.
  [[ $target == ltm ]] && options+=(-detect_leaks=0)
  status=0
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 "$binary" "${options[@]}" "$corpus" "$seeds/$target" \
    >"$log" 2>&1 || status=$?
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
  size=$(find "$corpus" -type f | wc -l)
  if [[ $status -eq 0 ]]; then
    result=ok
  else
    failed=1
    reason=$(grep -m 1 -E '^==[0-9]+==(ERROR|WARNING)|runtime error|ALARM|out-of-memory|deadly signal|readers disagree|unlocated diagnostic|uncaught exception|terminate called' "$log" || true)
    result="FAILED (exit $status): ${reason:-see $log}"
  fi
  printf '%-14s %12s %10s %8s  %s\n' "$target" "${executions:-?}" "${speed:-?}" "$size" "$result"
  if [[ $status -ne 0 ]]; then
    grep -E 'Test unit written to|artifact_prefix' "$log" | sed 's/^/    /' || true
    echo "    log: $log"
  fi
done
exit $failed
