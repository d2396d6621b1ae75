"""What the benchmark scripts share: where the project's accelnav-cli is built (DEFAULT_CLI,
for the scripts that score recordings through it), and the timing of one command as the speed
benchmarks measure it: wall time on a monotonic clock and the child's own peak RSS and CPU
time from wait4(), so one process's memory is never mixed with another's (bench_speed.sh and
bench_imu_speed.py)."""
import os
import subprocess
import sys
import time

REPO = os.path.abspath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DEFAULT_CLI = os.path.join(REPO, "build", "ci", "app", "accelnav-cli")


def run(argv):
    """Wall seconds, peak RSS in KiB, stderr text, CPU seconds (user + system) of one run."""
    began = time.perf_counter()
    child = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    err = child.stderr.read().decode()
    _, status, usage = os.wait4(child.pid, 0)
    wall = time.perf_counter() - began
    child.returncode = os.waitstatus_to_exitcode(status)
    if child.returncode != 0:
        sys.exit(f"{os.path.basename(argv[0])}: {' '.join(argv)} failed ({child.returncode}): {err}")
    return wall, usage.ru_maxrss, err, usage.ru_utime + usage.ru_stime
