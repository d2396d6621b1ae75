#!/usr/bin/env bash
# Speed and memory of `accelnav-cli process` against the vectorised numpy/pandas
# version of the same `improved` pipeline (process_numpy.py), measured side by side in
# one run. A benchmark that prints figures, never a timed test.
#
#   tests/bench/bench_speed.sh [--reps N] [--keep DIR]
#
# Environment: ACCELNAV_CLI (default: build/bench/app/accelnav-cli, built when missing),
# ACCELNAV_CLI_BEFORE (optional: an earlier build, timed in the same alternating runs, so
# a change's cost is a ratio measured under the same load),
# PYTHON (default: the Debian /usr/bin/python3, which sees python3-numpy/python3-pandas).
# Debian packages: .ci/install-deps --bench (python3-numpy python3-pandas time).
#
# It simulates a one-hour session (1412 strokes, about 432,000 samples at 120 Hz) and an
# eight-hour one (11,300 strokes) into a temporary directory, checks that both
# implementations give the same per-stroke distances, times both on the one-hour session
# (alternating, so a busy machine slows both alike) and measures peak RSS on the
# eight-hour session.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
reps=5
keep=""
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) reps="$2"; shift 2 ;;
    --keep) keep="$2"; shift 2 ;;
    *) echo "usage: $0 [--reps N] [--keep DIR]" >&2; exit 2 ;;
  esac
done

cli="${ACCELNAV_CLI:-$repo/build/bench/app/accelnav-cli}"
if [ ! -x "$cli" ]; then
  if [ -n "${ACCELNAV_CLI:-}" ]; then
    echo "bench_speed: ACCELNAV_CLI=$cli is not an executable" >&2
    exit 2
  fi
  echo "bench_speed: building accelnav-cli (Release) in $repo/build/bench" >&2
  cmake -S "$repo" -B "$repo/build/bench" -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DACCELNAV_BUILD_TESTS=OFF >/dev/null
  cmake --build "$repo/build/bench" --target accelnav-cli -j2 >/dev/null
fi

python="${PYTHON:-}"
if [ -z "$python" ]; then
  python=python3
  [ -x /usr/bin/python3 ] && python=/usr/bin/python3
fi
if ! "$python" -c 'import numpy, pandas' 2>/dev/null; then
  echo "bench_speed: $python cannot import numpy and pandas; run .ci/install-deps --bench" >&2
  exit 2
fi
gnu_time=""
[ -x /usr/bin/time ] && /usr/bin/time -f %M true >/dev/null 2>&1 && gnu_time=/usr/bin/time

if [ -n "$keep" ]; then
  work="$keep"
  mkdir -p "$work"
else
  work="$(mktemp -d "${TMPDIR:-/tmp}/accelnav-bench-speed.XXXXXX")"
  trap 'rm -rf "$work"' EXIT
fi

echo "accelnav-cli: $cli ($("$cli" --version 2>/dev/null | head -n1))"
echo "python:       $python ($("$python" -c 'import sys, numpy, pandas; print("Python", sys.version.split()[0], "numpy", numpy.__version__, "pandas", pandas.__version__)'))"
echo "machine:      $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "simulating the sessions into $work ..."
"$cli" simulate --strokes 1412 --seed 2026 -o "$work/hour1" >/dev/null
"$cli" simulate --strokes 11300 --seed 2027 -o "$work/hour8" >/dev/null

echo "checking that both give the same strokes (one-hour session) ..."
"$cli" process "$work/hour1/session.csv" --calibration "$work/hour1/calibration.json" --json \
  -o "$work/hour1/cli.json"
"$python" "$here/process_numpy.py" "$work/hour1/session.csv" --calibration "$work/hour1/calibration.json" \
  --json -o "$work/hour1/numpy.json"
agreement=0
if ! "$python" "$here/process_numpy.py" --compare "$work/hour1/numpy.json" "$work/hour1/cli.json" \
    --tolerance-cm 1e-3 | sed 's/^/  /'; then
  agreement=1
fi

# The timing harness (bench_harness.py): wall time on a monotonic clock and each child's
# own peak RSS from wait4(), so one process's memory is never mixed with another's.
BENCH_HERE="$here" BENCH_CLI="$cli" BENCH_CLI_BEFORE="${ACCELNAV_CLI_BEFORE:-}" BENCH_PY="$python" BENCH_SCRIPT="$here/process_numpy.py" BENCH_WORK="$work" \
BENCH_REPS="$reps" BENCH_GNU_TIME="$gnu_time" "$python" - <<'EOF'
import os, re, statistics, subprocess, sys

sys.path.insert(0, os.environ["BENCH_HERE"])
from bench_harness import run

cli, py, script, work = (os.environ[k] for k in ("BENCH_CLI", "BENCH_PY", "BENCH_SCRIPT", "BENCH_WORK"))
cli_before = os.environ.get("BENCH_CLI_BEFORE", "")
reps = int(os.environ["BENCH_REPS"])
gnu_time = os.environ["BENCH_GNU_TIME"]

def cli_argv(session, binary=None):
    d = os.path.join(work, session)
    return [binary or cli, "process", f"{d}/session.csv", "--calibration", f"{d}/calibration.json", "--json",
            "-o", f"{d}/cli.json"]

def numpy_argv(session):
    d = os.path.join(work, session)
    return [py, script, f"{d}/session.csv", "--calibration", f"{d}/calibration.json", "--json",
            "-o", f"{d}/numpy.json", "--timing"]

def samples(session):
    with open(os.path.join(work, session, "session.csv"), "rb") as f:
        return sum(1 for line in f if line[:1] not in (b"#", b"t"))

cli_runs, numpy_runs, inproc, before_runs = [], [], [], []
for _ in range(reps):   # alternating, so a change of load hits both
    cli_runs.append(run(cli_argv("hour1")))
    if cli_before:
        before_runs.append(run(cli_argv("hour1", cli_before)))
    numpy_runs.append(run(numpy_argv("hour1")))
    m = re.search(r"in ([0-9.]+) s \(after imports\)", numpy_runs[-1][2])
    inproc.append(float(m.group(1)) if m else float("nan"))
cli8 = [run(cli_argv("hour8")) for _ in range(3)]
numpy8 = run(numpy_argv("hour8"))
gnu_rss8 = None
if gnu_time:
    out = subprocess.run([gnu_time, "-f", "%M"] + cli_argv("hour8"), stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True, check=True).stderr
    gnu_rss8 = int(out.strip().splitlines()[-1])

n1, n8 = samples("hour1"), samples("hour8")
best = lambda runs: min(r[0] for r in runs)
median = lambda runs: statistics.median(r[0] for r in runs)
rss = lambda runs: max(r[1] for r in runs) / 1024.0
cpu = lambda runs: statistics.median(r[3] for r in runs)
print()
print(f"one-hour session: {n1:,} samples, 1412 strokes; eight-hour session: {n8:,} samples, 11300 strokes")
print(f"{reps} alternating runs on the one-hour session, 3 accelnav-cli runs and 1 numpy run on the eight-hour one")
print()
print(f"{'':38} {'best s':>8} {'median s':>9} {'peak RSS MiB':>13} {'median CPU s':>13}")
print(f"{'accelnav-cli process, 1 h':38} {best(cli_runs):8.3f} {median(cli_runs):9.3f} {rss(cli_runs):13.1f} {cpu(cli_runs):13.3f}")
if before_runs:
    print(f"{'earlier accelnav-cli, 1 h':38} {best(before_runs):8.3f} {median(before_runs):9.3f} {rss(before_runs):13.1f} {cpu(before_runs):13.3f}")
    print(f"{'this build / earlier, 1 h':38} {best(cli_runs) / best(before_runs):7.2f}x {median(cli_runs) / median(before_runs):8.2f}x "
          f"{'':>13} {cpu(cli_runs) / cpu(before_runs):12.2f}x")
print(f"{'process_numpy.py, 1 h (whole command)':38} {best(numpy_runs):8.3f} {median(numpy_runs):9.3f} {rss(numpy_runs):13.1f} {cpu(numpy_runs):13.3f}")
print(f"{'process_numpy.py, 1 h (after imports)':38} {min(inproc):8.3f} {statistics.median(inproc):9.3f} {'':>13}")
print(f"{'speed-up, whole command':38} {best(numpy_runs) / best(cli_runs):7.1f}x {median(numpy_runs) / median(cli_runs):8.1f}x "
      f"{'':>13} {cpu(numpy_runs) / cpu(cli_runs):12.1f}x")
print(f"{'speed-up, numpy after imports':38} {min(inproc) / best(cli_runs):7.1f}x {statistics.median(inproc) / median(cli_runs):8.1f}x")
print(f"{'accelnav-cli process, 8 h':38} {best(cli8):8.3f} {median(cli8):9.3f} {rss(cli8):13.1f} {cpu(cli8):13.3f}")
print(f"{'process_numpy.py, 8 h':38} {numpy8[0]:8.3f} {'':>9} {numpy8[1] / 1024.0:13.1f} {numpy8[3]:13.3f}")
if gnu_rss8 is not None:
    print(f"{'accelnav-cli 8 h, GNU time %M':38} {'':>8} {'':>9} {gnu_rss8 / 1024.0:13.1f}")
print()
print(f"accelnav-cli throughput: {n1 / best(cli_runs) / 1e6:.2f} M samples/s (1 h), {n8 / best(cli8) / 1e6:.2f} M samples/s (8 h)")
peak8 = max(rss(cli8), (gnu_rss8 or 0) / 1024.0)
ratio = median(numpy_runs) / median(cli_runs)
print(f"acceptance: median speed-up {ratio:.1f}x (target >= 5x): {'met' if ratio >= 5 else 'NOT met'}; "
      f"8 h peak RSS {peak8:.1f} MiB (target < 100 MB): {'met' if peak8 * 1.048576 < 100 else 'NOT met'}")
EOF
if [ "$agreement" -ne 0 ]; then
  echo "bench_speed: the numpy and accelnav-cli strokes differ (see above)" >&2
  exit 1
fi
