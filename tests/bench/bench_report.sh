#!/usr/bin/env bash
# Wall time of `accelnav-cli report` on one thread against N threads, on the same
# sessions in one run (alternating, so a busy machine slows both alike), and a check
# that both give byte-identical JSON and CSV. A benchmark that prints figures, never a
# timed test.
#
#   tests/bench/bench_report.sh [--sessions 200] [--strokes 23] [--jobs 2] [--reps 3] [--keep DIR]
#
# ACCELNAV_CLI: the accelnav-cli to run (default build/ci/app/accelnav-cli). 23 strokes
# of the simulated experiment make a session of about one minute.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
cli="${ACCELNAV_CLI:-$repo/build/ci/app/accelnav-cli}"
sessions=200 strokes=23 jobs=2 reps=3 keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --sessions) sessions="$2"; shift 2 ;;
    --strokes) strokes="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    *) echo "usage: $0 [--sessions N] [--strokes N] [--jobs N] [--reps N] [--keep DIR]" >&2; exit 2 ;;
  esac
done
work="${keep:-$(mktemp -d)}"
[ -n "$keep" ] || trap 'rm -rf "$work"' EXIT
mkdir -p "$work/runs" "$work/one" "$work/many"

if [ ! -f "$work/runs/s$sessions/session.csv" ]; then
  for k in $(seq 1 "$sessions"); do
    "$cli" simulate --strokes "$strokes" --seed "$k" -o "$work/runs/s$k" > /dev/null
  done
fi
cal="$work/runs/s1/calibration.json"

seconds() {   # seconds JOBS OUTDIR: wall time of one report run
  local start end
  start=$(date +%s.%N)
  "$cli" report "$work/runs" --ground-truth "$work/runs" --calibration "$cal" --jobs "$1" \
    --csv "$2/csv" --json > "$2/report.json" 2> /dev/null
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

one=() many=()
for r in $(seq 1 "$reps"); do
  one+=("$(seconds 1 "$work/one")")
  many+=("$(seconds "$jobs" "$work/many")")
done
cmp -s "$work/one/report.json" "$work/many/report.json" && same_json=yes || same_json=NO
diff -rq "$work/one/csv" "$work/many/csv" > /dev/null && same_csv=yes || same_csv=NO

best() { printf '%s\n' "$@" | sort -g | head -1; }
b1=$(best "${one[@]}") bn=$(best "${many[@]}")
samples=$(grep -o '"samples": [0-9]*' "$work/one/report.json" | awk '{s += $2} END {print s}')
printf '%d sessions of %d strokes (%d samples), 7 configurations, %d runs each\n' "$sessions" "$strokes" "$samples" "$reps"
printf '%-22s %s\n' "--jobs 1, s:" "${one[*]}"
printf '%-22s %s\n' "--jobs $jobs, s:" "${many[*]}"
printf 'best --jobs %d / --jobs 1: %.3f\n' "$jobs" "$(echo "$bn / $b1" | bc -l)"
printf 'identical JSON: %s, identical CSV: %s\n' "$same_json" "$same_csv"
