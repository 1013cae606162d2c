#!/usr/bin/env bash
# `collapse run`, the local engine, on coarse Case 2 runs:
#  1. three runs on 2 workers, one made to diverge: the other two finish,
#     the failure is reported with the tail of its log, exit status 1, and
#     a second call redoes nothing;
#  2. a campaign killed with kill -9 mid-run, its latest time then cut short
#     as a kill during a write leaves it, sets that time aside, resumes from
#     the one before and finishes, with the same H and L as an
#     uninterrupted run;
#  3. SIGINT stops it cleanly: exit status 130, the run back to pending;
#  4. --ranks 2 decomposes and runs on 2 MPI ranks, with the serial H and L,
#     and reconstructs the written times (none when the run ended before its
#     first write, which is done, not failed);
#     one rank killed with kill -9 ends the run as failed at once (not
#     hung), with the log tail, and --retry-failed resumes it; a run
#     stopped on 2 ranks, resumed serially and then on 2 ranks again
#     resumes each time from its latest time;
#  5. two drivers started together on one case never run two solvers.
# Usage: run_engine_test.sh <case2-loose spec> <work dir>
set -euo pipefail
source "$(dirname "$0")/../lib.sh"
work=$2/engine
rm -rf "$work" && mkdir -p "$work"
short=(--set cell_size=0.005 --set time.end=0.2 --set write_interval=0.1)
for name in a b bad; do generate_case "$1" "$work/$name" "${short[@]}"; done
sed -i 's/volScalarFieldValue c 0.553/volScalarFieldValue c 0.59/' "$work/bad/system/setFieldsDict"

# 1. a failing run does not take the others down
status=0
collapse run "$work/a" "$work/bad" "$work/b" --jobs 2 --progress 1 > "$work/run1.out" 2>&1 || status=$?
check "exit status with one failed run" "$status" near "1:0"
grep -q "^status=done" "$work/a/run-state" && grep -q "^status=done" "$work/b/run-state" \
    || { echo "a and b are not done:"; cat "$work/run1.out"; exit 1; }
grep -q "^status=failed" "$work/bad/run-state" || { echo "bad is not failed"; exit 1; }
grep -q "bad: FAILED" "$work/run1.out" && grep -q "run diverged at t = " "$work/run1.out" \
    || { echo "no failure report with the log tail:"; cat "$work/run1.out"; exit 1; }
size=$(stat -c %s "$work/a/log.solver")
collapse run "$work/a" "$work/b" > "$work/run2.out" 2>&1
grep -q "a: done already" "$work/run2.out" || { cat "$work/run2.out"; exit 1; }
check "log of a finished run untouched" "$(stat -c %s "$work/a/log.solver")" near "$size:0"

# 2. kill -9, then resume
long=(--set cell_size=0.005 --set time.end=0.6 --set write_interval=0.1)
generate_case "$1" "$work/whole" "${long[@]}"
generate_case "$1" "$work/killed" "${long[@]}"
collapse run "$work/whole" > "$work/whole.out" 2>&1
setsid collapse run "$work/killed" --progress 1 > "$work/killed.out" 2>&1 &
for _ in $(seq 1 600); do
    grep -q "^Time = 0.3" "$work/killed/log.solver" 2>/dev/null && break
    sleep 0.1
done
pgid=$(ps -o pgid= -p $! | tr -d ' ')
kill -9 -- "-$pgid"
sleep 0.5
grep -q "^status=running" "$work/killed/run-state" || { echo "killed run is not marked running"; exit 1; }
# The kill may or may not have landed while a time was being written: cut
# the latest time's Us short as such a kill does, so that the resume meets a
# torn write every time.
latest=$(latest_time "$work/killed")
[ "$latest" != 0 ] || { echo "no time written before the kill"; exit 1; }
truncate -s 2000 "$work/killed/$latest/Us"
collapse run "$work/killed" > "$work/resumed.out" 2>&1 || { cat "$work/resumed.out"; exit 1; }
grep -q "killed: resuming" "$work/resumed.out" || { cat "$work/resumed.out"; exit 1; }
grep -q "killed: time $latest is incomplete (.*Us cut short); set aside as .*$latest.torn" "$work/resumed.out" \
    || { echo "the torn time $latest was not set aside:"; cat "$work/resumed.out"; exit 1; }
[ -f "$work/killed/$latest.torn/Us" ] || { echo "the torn time was not kept"; exit 1; }
check_same_columns 0.001 "resumed" "$work/killed" "$work/whole" 'H(c=0.5)' 'L(c=0.5)'

# 3. SIGINT
generate_case "$1" "$work/interrupted" "${long[@]}"
collapse run "$work/interrupted" > "$work/interrupted.out" 2>&1 &
pid=$!
for _ in $(seq 1 600); do
    grep -q "^Time = 0.1" "$work/interrupted/log.solver" 2>/dev/null && break
    sleep 0.1
done
kill -INT $pid
status=0
wait $pid || status=$?
check "exit status after SIGINT" "$status" near "130:0"
grep -q "^status=pending" "$work/interrupted/run-state" || { cat "$work/interrupted/run-state"; exit 1; }

# 4. MPI ranks
generate_case "$1" "$work/ranks2" "${short[@]}"
collapse run "$work/ranks2" --ranks 2 > "$work/ranks2.out" 2>&1 || { tail -30 "$work/ranks2/log.solver"; exit 1; }
[ -d "$work/ranks2/processor1" ] || { echo "not decomposed"; exit 1; }
for t in 0.1 0.2; do
    [ -f "$work/ranks2/$t/c" ] || { echo "time $t not reconstructed:"; ls "$work/ranks2"; exit 1; }
done
check_same_columns 0.01 "on 2 ranks" "$work/ranks2" "$work/a" 'H(c=0.5)' 'L(c=0.5)'

# Stopped on 2 ranks before its times were gathered, resumed serially, then
# on 2 ranks again: each resumes from the latest time, wherever it lies
generate_case "$1" "$work/switch" "${long[@]}"
collapse run "$work/switch" --ranks 2 > "$work/switch1.out" 2>&1 &
pid=$!
for _ in $(seq 1 1200); do
    [ -f "$work/switch/processor1/0.2/uniform/time" ] && break
    sleep 0.1
done
kill -INT $pid
wait $pid || true
check_rank_switch_resume "$work/switch" "$work/whole"

# A multi-rank run that ends before its first write has nothing to
# reconstruct, and is done
generate_case "$1" "$work/unwritten" --set cell_size=0.005 --set time.end=0.05 --set write_interval=0.1
collapse run "$work/unwritten" --ranks 2 > "$work/unwritten.out" 2>&1 || { cat "$work/unwritten.out"; exit 1; }
grep -q "^status=done" "$work/unwritten/run-state" || { cat "$work/unwritten/run-state"; exit 1; }

# One rank dies: the run fails at once, and --retry-failed resumes it
generate_case "$1" "$work/rankdies" "${long[@]}"
collapse run "$work/rankdies" --ranks 2 --progress 100 > "$work/rankdies.out" 2>&1 & driver=$!
for _ in $(seq 1 1200); do
    grep -q "^Time = 0.25" "$work/rankdies/log.solver" 2>/dev/null && break
    sleep 0.1
done
ranks=$(for p in $(pgrep -f "granularTwoPhaseFoam -parallel"); do  # the ranks, not mpirun
            [ "$(readlink "/proc/$p/cwd")" = "$(realpath "$work/rankdies")" ] \
                && [ "$(cat "/proc/$p/comm")" != mpirun ] && echo "$p"; done)
[ "$(echo "$ranks" | wc -w)" = 2 ] || { echo "not two ranks running: $ranks"; exit 1; }
kill -9 "$(echo "$ranks" | tail -1)"
killed_at=$SECONDS
status=0
wait $driver || status=$?
check "exit status after a rank died" "$status" near "1:0"
check "seconds from the kill to the end of the run" "$((SECONDS - killed_at))" lt 30
grep -q "rankdies: FAILED: .*killed by signal 9" "$work/rankdies.out" && grep -q "tail of .*log.solver" "$work/rankdies.out" \
    || { echo "no failure report with the log tail:"; cat "$work/rankdies.out"; exit 1; }
grep -q "^status=failed" "$work/rankdies/run-state" || { cat "$work/rankdies/run-state"; exit 1; }
collapse run "$work/rankdies" --ranks 2 --retry-failed > "$work/rankdies.retry.out" 2>&1 \
    || { cat "$work/rankdies.retry.out"; exit 1; }
grep -q "^status=done" "$work/rankdies/run-state" || { cat "$work/rankdies/run-state"; exit 1; }
first=$(awk '/Starting time loop/ { n++; next } n == 2 && /^Time = / { print $3; exit }' "$work/rankdies/log.solver")
check "first time of the retry [s] (resumed, not restarted)" "$first" gt 0.1
check_same_columns 0.01 "retried" "$work/rankdies" "$work/whole" 'H(c=0.5)' 'L(c=0.5)'

# 5. two drivers started together on one case: one runs it, the other
#    leaves it alone, names the holder and exits with status 75
generate_case "$1" "$work/twice" "${short[@]}"
collapse run "$work/twice" > "$work/twice1.out" 2>&1 & first=$!
collapse run "$work/twice" > "$work/twice2.out" 2>&1 & second=$!
s1=0; wait $first || s1=$?
s2=0; wait $second || s2=$?
[ "$(cat "$work/twice1.out" "$work/twice2.out" | grep -c 'twice: starting')" = 1 ] \
    || { echo "not exactly one driver started the run:"; cat "$work/twice1.out" "$work/twice2.out"; exit 1; }
[ "$(grep -c '^Starting time loop' "$work/twice/log.solver")" = 1 ] || { echo "the solver ran more than once"; exit 1; }
statuses=$(printf '%s\n' "$s1" "$s2" | sort | paste -sd' ')
[ "$statuses" = "0 75" ] || { echo "exit statuses $statuses, not 0 and 75"; cat "$work/twice1.out" "$work/twice2.out"; exit 1; }
grep -qh "twice: in use by pid [0-9]* on .* since .* UTC" "$work/twice1.out" "$work/twice2.out" \
    || { echo "the second driver did not name the holder"; cat "$work/twice1.out" "$work/twice2.out"; exit 1; }
grep -q "^status=done" "$work/twice/run-state" || { cat "$work/twice/run-state"; exit 1; }
