#!/usr/bin/env bash
# Builds the `fuzz` preset (clang, libFuzzer, ASan + UBSan) and runs each fuzz target for
# SECONDS from the committed corpus; fails if any target reports a crash, a leak, a
# sanitizer error, a broken promise (tests/fuzz/fuzz_checks.h), a hang or an out-of-memory.
#
#   tests/fuzz/run_fuzzers.sh [--no-build] [--jobs N] [SECONDS] [TARGET...]
#
#   SECONDS    time per target (default 60)
#   TARGET     zstar3_decoder line_decoder session_reader calibration_file
#              ground_truth_file cli_options (default: all)
#   --no-build use the binaries already in build/fuzz
#   --jobs N   run N targets at a time (default 1; the CI machine has 2 cores)
#
# Each run starts from tests/fuzz/corpus/<target> and writes what it discovers to
# build/fuzz/fuzz-work/<target> (never to the committed corpus); a failing input is saved
# as build/fuzz/fuzz-artifacts/<target>/crash-*, leak-*, timeout-* or oom-*. Reproduce it
# with `build/fuzz/tests/fuzz/fuzz_<target> FILE`.
set -euo pipefail
cd "$(dirname "$0")/../.."

all_targets=(zstar3_decoder line_decoder session_reader calibration_file ground_truth_file cli_options)
build=1
jobs=1
seconds=60
targets=()
while [ $# -gt 0 ]; do
    case "$1" in
        --no-build) build=0 ;;
        --jobs) shift; jobs=${1:?--jobs needs a number} ;;
        --help|-h) sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
        [0-9]*) seconds=$1 ;;
        *)
            if [[ " ${all_targets[*]} " != *" $1 "* ]]; then
                echo "run_fuzzers.sh: unknown target '$1' (targets: ${all_targets[*]})" >&2
                exit 2
            fi
            targets+=("$1") ;;
    esac
    shift
done
[ ${#targets[@]} -gt 0 ] || targets=("${all_targets[@]}")

if [ "$build" -eq 1 ]; then
    # Only the fuzz executables: accelnav-cli and the seed generator are not needed here.
    cmake --preset fuzz >/dev/null
    cmake --build --preset fuzz --target "${targets[@]/#/fuzz_}"
fi

bin_dir=build/fuzz/tests/fuzz
work_root=build/fuzz/fuzz-work
artifact_root=build/fuzz/fuzz-artifacts
log_root=build/fuzz/fuzz-logs
mkdir -p "$work_root" "$artifact_root" "$log_root"

# Leaks are checked after every input by libFuzzer itself; a sanitizer report aborts.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:allocator_may_return_null=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

run_target() {
    local target=$1
    local binary=$bin_dir/fuzz_$target
    local work=$work_root/$target
    local artifacts=$artifact_root/$target/
    local log=$log_root/$target.log
    if [ ! -x "$binary" ]; then
        echo "run_fuzzers.sh: $binary is missing (build the fuzz preset)" >&2
        return 1
    fi
    rm -rf "$work" "$artifacts"
    mkdir -p "$work" "$artifacts"
    local dict=()
    [ ! -f "tests/fuzz/dict/$target.dict" ] || dict=(-dict="tests/fuzz/dict/$target.dict")
    local status=0
    # -timeout: one input taking 10 s is a hang; -rss_limit_mb: memory must stay bounded.
    "$binary" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
        -artifact_prefix="$artifacts" "${dict[@]}" "$work" "tests/fuzz/corpus/$target" >"$log" 2>&1 || status=$?
    local executions
    executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    local found
    found=$(find "$artifacts" -type f | head -5)
    if [ "$status" -ne 0 ] || [ -n "$found" ] || grep -qE '^SUMMARY: |ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer)|broken promise' "$log"; then
        echo "FAIL $target after ${executions:-?} inputs (exit $status); log $log"
        grep -E 'broken promise|^  [^ ]|ERROR:|SUMMARY:|#0 |#1 |#2 |#3 |Test unit written' "$log" | head -30 || true
        return 1
    fi
    echo "ok   $target: ${executions:-?} inputs in ${seconds} s, $(find "$work" -type f | wc -l) new corpus entries"
}

echo "run_fuzzers.sh: ${#targets[@]} target(s), ${seconds} s each, $jobs at a time"
failed=0
running=0
pids=()
for target in "${targets[@]}"; do
    run_target "$target" &
    pids+=($!)
    running=$((running + 1))
    if [ "$running" -ge "$jobs" ]; then
        wait "${pids[0]}" || failed=1
        pids=("${pids[@]:1}")
        running=$((running - 1))
    fi
done
for pid in "${pids[@]}"; do
    wait "$pid" || failed=1
done
if [ "$failed" -ne 0 ]; then
    echo "run_fuzzers.sh: a fuzz target failed" >&2
    exit 1
fi
echo "run_fuzzers.sh: every target ran ${seconds} s clean"
