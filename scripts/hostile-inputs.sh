#!/usr/bin/env bash
# Feeds every input format the hostile files people and programs produce, through the tool that reads it, and
# prints what each gives: the exit status, the first line of the message, the peak memory and the time.
#
#   scripts/hostile-inputs.sh [BUILD_DIR]          # default build/; prints a Markdown table
#
# Per format: empty, random binary, a NUL byte, bytes that are not UTF-8, CRLF line ends, the file cut in the
# middle, a 10 MB line, a 100 MB file, 10^5 levels of nesting (formats that nest) and, for Cassandra, a count
# of 10^9 states. Each starts from a valid file of the repository, so only the one defect differs. The
# contract (README, "Bad input"): a located `file:line:col: error:` message and exit 30, or the file read as
# valid; never a crash (exit >= 128), a hang or a partial output file.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
scratch=$(mktemp -d /tmp/saphari-hostile.XXXXXX)
trap 'rm -rf "$scratch"' EXIT

hatp="$build/apps/hatp-plan/hatp-plan"
wm="$build/apps/wm-run/wm-run"
solver="$build/apps/dialogue-solve/dialogue-solve"
replay="$build/apps/trace-replay/trace-replay"
for tool in "$hatp" "$wm" "$solver" "$replay"; do
  [[ -x $tool ]] || { echo "hostile-inputs: no $tool (build first)" >&2; exit 31; }
done

# The valid file each format's cases start from, and the command that reads a file of that format ({} is it).
declare -A base command nest_open nest_close
base[hddl-domain]=domains/airbus/domain.hddl
command[hddl-domain]="$hatp {} problems/airbus/p1.hddl -q -o $scratch/out.plan"
base[hddl-problem]=problems/airbus/p1.hddl
command[hddl-problem]="$hatp domains/airbus/domain.hddl {} -q -o $scratch/out.plan"
base[plan]=tests/golden/plans/airbus-p1-optimal.plan
command[plan]="$wm --ltm domains/airbus/ltm.pl --plan {} --world problems/airbus/p1-nominal.world.toml --config domains/airbus/executive.toml -q -o $scratch/out.trace"
base[world]=problems/airbus/p1-nominal.world.toml
command[world]="$wm --ltm domains/airbus/ltm.pl --plan tests/golden/plans/airbus-p1-optimal.plan --world {} --config domains/airbus/executive.toml -q -o $scratch/out.trace"
base[ltm]=domains/airbus/ltm.pl
command[ltm]="$wm --ltm {} --plan tests/golden/plans/airbus-p1-optimal.plan --world problems/airbus/p1-nominal.world.toml --config domains/airbus/executive.toml -q -o $scratch/out.trace"
base[cassandra]=tests/data/pomdp/tiger.pomdp
command[cassandra]="$solver solve {} --max-trials 20 -q -o $scratch/out.policy"
base[dialogue]=domains/airbus/dialogue.toml
command[dialogue]="$solver compile {} -q -o $scratch/out.pomdp"
base[policy]=tests/golden/policies/airbus-dialogue.policy
command[policy]="$wm --ltm domains/airbus/ltm.pl --world problems/airbus/dialogue-clarify.world.toml --config domains/airbus/executive.toml --dialogue domains/airbus/dialogue.toml --policy {} -q -o $scratch/out.trace"
base[trace]=traces/airbus/p1-nominal.trace
command[trace]="$replay check {}"
# How each format nests: the text 10^5 levels deep is OPEN x 10^5, then CLOSE x 10^5, after the valid file.
nest_open[hddl-domain]='('
nest_close[hddl-domain]=')'
nest_open[hddl-problem]='('
nest_close[hddl-problem]=')'
nest_open[plan]='['
nest_close[plan]=']'
nest_open[world]='['
nest_close[world]=']'
nest_open[ltm]='f('
nest_close[ltm]=')'
nest_open[dialogue]='['
nest_close[dialogue]=']'
nest_open[trace]='['
nest_close[trace]=']'
formats=${SAPHARI_HOSTILE_FORMATS:-"hddl-domain hddl-problem plan world ltm cassandra dialogue policy trace"}

# make CASE FORMAT FILE: writes the hostile file for CASE, from the format's valid file.
make_case() {
  local case=$1 format=$2 out=$3 valid=${base[$2]}
  python3 - "$case" "$format" "$valid" "$out" "${nest_open[$format]:-}" "${nest_close[$format]:-}" <<'PY'
import random, sys
case, fmt, valid, out, nest_open, nest_close = sys.argv[1:7]
data = open(valid, 'rb').read()
comment = {'hddl-domain': b';', 'hddl-problem': b';', 'ltm': b'%', 'cassandra': b'#', 'world': b'#',
           'dialogue': b'#', 'policy': b'#', 'plan': b';;', 'trace': None}[fmt]
middle = data.find(b'\n', len(data) // 2) + 1
if case == 'empty':
    data = b''
elif case == 'binary':
    data = random.Random(8).randbytes(4096)
elif case == 'nul':
    data = data[:middle] + b'\0' + data[middle:]
elif case == 'not-utf8':
    data = data[:middle] + b'\xff\xfe' + data[middle:]
elif case == 'crlf':
    data = data.replace(b'\n', b'\r\n')
elif case == 'truncated':
    data = data[:len(data) // 2]
elif case == 'long-line':
    # a 10 MB line after the valid text (the first line is a header in some formats): a comment where the
    # format has comments, else a JSON event whose name is the 10 MB
    filler = b'x' * (10 << 20)
    data = data + ((comment + b' ' + filler + b'\n') if comment else (b'{"event":"' + filler + b'"}\n'))
elif case == '100mb':
    line = (comment + b' ' + b'y' * 120 + b'\n') if comment else (b'{"event":"' + b'y' * 120 + b'"}\n')
    data = data + line * ((100 << 20) // len(line))
elif case == 'deep':
    if not nest_open:
        data = b''
    else:
        data = data + (b'' if data.endswith(b'\n') else b'\n') + (b'x = ' if fmt in ('world', 'dialogue') else b'') + \
            nest_open.encode() * 100000 + nest_close.encode() * 100000 + b'\n'
elif case == 'huge-count':
    data = data.replace(b'states: tiger-left tiger-right', b'states: 1000000000', 1)
open(out, 'wb').write(data)
PY
}

printf '| format | input | exit | message (first line) | peak RSS | time |\n|---|---|---|---|---|---|\n'
for format in $formats; do
  for case in empty binary nul not-utf8 crlf truncated long-line 100mb deep huge-count; do
    [[ $case == deep && -z ${nest_open[$format]:-} ]] && continue
    [[ $case == huge-count && $format != cassandra ]] && continue
    file="$scratch/$case.${base[$format]##*.}"
    make_case "$case" "$format" "$file"
    rm -f "$scratch"/out.*
    cmd=${command[$format]//\{\}/$file}
    status=0
    # shellcheck disable=SC2086  # the command is words
    /usr/bin/time -f '%M %e' -o "$scratch/time" timeout 120 $cmd >/dev/null 2>"$scratch/err" || status=$?
    read -r kilobytes seconds < <(tail -n 1 "$scratch/time") || true
    message=$({ grep -av '^Command exited with non-zero status' "$scratch/err" || true; } | head -n 1 |
      sed "s|$scratch/||g" | cut -c1-150)
    if [[ -z $message && $status -eq 20 ]]; then
      message="(read as valid; the run stopped at its limit)"
    elif [[ -z $message ]]; then
      message="(read as valid)"
    fi
    partial=""
    # Exit 20 (a limit reached) writes the result by design; any other failure must leave no output file.
    if [[ $status -ne 0 && $status -ne 20 ]] && compgen -G "$scratch/out.*" >/dev/null; then
      partial=" (PARTIAL OUTPUT LEFT)"
    fi
    printf '| %s | %s | %s%s | %s | %s MB | %s s |\n' "$format" "$case" "$status" "$partial" "${message//|/\\|}" \
      "$((${kilobytes:-0} / 1024))" "${seconds:-?}"
    rm -f "$file"
  done
done
