#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time: run_fuzz_target.sh EXE WORK SECONDS SEEDS...
# New inputs go to WORK/corpus (the seed folders are only read); a finding is saved as
# WORK/finding-* and fails the run. Prints libFuzzer's final statistics (executions,
# coverage), or on a finding its report.
set -uo pipefail
exe=$1 work=$2 seconds=$3
shift 3
mkdir -p "$work/corpus"
for folder in "$@"; do
  mkdir -p "$folder"  # a seed folder made at start-up (the state's) may not exist yet
done
log="$work/last_run.log"
# -timeout: an input that takes this long is a hang; -rss_limit_mb/-malloc_limit_mb: a file
# that makes a reader allocate this much is a finding (it should be refused first).
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  "$exe" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 \
  -print_final_stats=1 -artifact_prefix="$work/finding-" "$work/corpus" "$@" >"$log" 2>&1
status=$?
if [ "$status" -ne 0 ]; then
  grep -v -E "^#[0-9]+" "$log" | head -n 120
  echo "fuzz: finding saved as $work/finding-*; full log $log"
else
  grep -E "INITED|DONE|^stat::|^Done" "$log"
fi
exit "$status"
