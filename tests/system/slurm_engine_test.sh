#!/usr/bin/env bash
# `collapse run --engine slurm` against a real single-node SLURM that this
# test starts itself (slurm_cluster.sh), on coarse Case 2 runs:
#  1. three runs as one job array, one made to diverge: two done and
#     extracted, one failed with the tail of its log, exit status 1; a
#     second call submits nothing;
#  2. --no-wait submits and returns; the same command again follows the
#     job to its end;
#  3. a task stopped by scancel is failed ("stopped by SLURM"); with
#     --retry-failed it resumes from its last written time, and H and L
#     equal an uninterrupted run's;
#  4. --ranks 2: srun runs the decomposed case, with the serial H and L,
#     and the written times are reconstructed;
#  5. a 2-rank task cancelled before its times were gathered resumes
#     serially from its latest time, then on 2 ranks again, with the H and
#     L of the uninterrupted run;
#  6. two drivers started together on one case submit it once.
# Usage: slurm_engine_test.sh <case2-loose spec> <work dir>
set -euo pipefail
here=$(dirname "$0")
source "$here/../lib.sh"
source "$here/slurm_cluster.sh"
work=$2/slurm
rm -rf "$work" && mkdir -p "$work"
start_slurm_cluster "$work/cluster"
slurm=(--engine slurm --poll 0.5 --progress 2)
short=(--set cell_size=0.005 --set time.end=0.2 --set write_interval=0.1)

# 1. one failing run among three
for name in a b bad; do generate_case "$1" "$work/$name" "${short[@]}"; done
sed -i 's/volScalarFieldValue c 0.553/volScalarFieldValue c 0.59/' "$work/bad/system/setFieldsDict"
status=0
collapse run "$work/a" "$work/bad" "$work/b" "${slurm[@]}" > "$work/run1.out" 2>&1 || status=$?
cat "$work/run1.out"
check "exit status with one failed run" "$status" near "1:0"
grep -q "submitted 3 runs as job array" "$work/run1.out" || { echo "not one job array"; exit 1; }
for name in a b; do
    grep -q "^status=done" "$work/$name/run-state" || { echo "$name is not done"; exit 1; }
    collapse extract "$work/$name" --out "$work/$name.h5" > /dev/null
    h5dump -a /run_status "$work/$name.h5" | grep -q '"done"' || { echo "$name.h5: status not done"; exit 1; }
done
grep -q "^status=failed" "$work/bad/run-state" || { echo "bad is not failed"; exit 1; }
grep -q "bad: FAILED" "$work/run1.out" && grep -q "run diverged at t = " "$work/run1.out" \
    || { echo "no failure report with the log tail"; exit 1; }
collapse run "$work/a" "$work/b" "${slurm[@]}" > "$work/run2.out" 2>&1
grep -q "a: done already" "$work/run2.out" && ! grep -q "submitted" "$work/run2.out" \
    || { cat "$work/run2.out"; exit 1; }

# 2. submit without waiting, then follow
generate_case "$1" "$work/later" "${short[@]}"
collapse run "$work/later" "${slurm[@]}" --no-wait > "$work/nowait.out" 2>&1
grep -q "1 queued on SLURM" "$work/nowait.out" || { cat "$work/nowait.out"; exit 1; }
grep -q "^job=[0-9]*_0" "$work/later/run-state" || { cat "$work/later/run-state"; exit 1; }
collapse run "$work/later" "${slurm[@]}" > "$work/follow.out" 2>&1 || { cat "$work/follow.out"; exit 1; }
grep -q "later: queued as" "$work/follow.out" && ! grep -q "submitted" "$work/follow.out" \
    || { cat "$work/follow.out"; exit 1; }
grep -q "^status=done" "$work/later/run-state" || { echo "later is not done"; exit 1; }

# 3. scancel mid-run, then --retry-failed resumes
long=(--set cell_size=0.005 --set time.end=0.6 --set write_interval=0.1)
generate_case "$1" "$work/whole" "${long[@]}"
generate_case "$1" "$work/cancelled" "${long[@]}"
collapse run "$work/whole" "${slurm[@]}" > "$work/whole.out" 2>&1 || { cat "$work/whole.out"; exit 1; }
collapse run "$work/cancelled" "${slurm[@]}" > "$work/cancelled.out" 2>&1 &
follower=$!
for _ in $(seq 1 600); do
    grep -q "^Time = 0.3" "$work/cancelled/log.solver" 2>/dev/null && break
    sleep 0.1
done
scancel "$(sed -n 's/^job=//p' "$work/cancelled/run-state")"
status=0
wait $follower || status=$?
check "exit status after scancel" "$status" near "1:0"
grep -q "stopped by SLURM" "$work/cancelled/run-state" || { cat "$work/cancelled.out"; exit 1; }
collapse run "$work/cancelled" "${slurm[@]}" --retry-failed > "$work/retried.out" 2>&1 \
    || { cat "$work/retried.out"; exit 1; }
grep -q "^Starting time loop" "$work/cancelled/log.solver"
[ "$(grep -c '^Create time' "$work/cancelled/log.solver")" -ge 2 ] || { echo "not run twice"; exit 1; }
grep -q "^Time = 0.3" "$work/cancelled/log.solver"
ls "$work/cancelled/postProcessing/collapse" | grep -qv '^0$' \
    || { echo "the retry did not resume from a written time"; ls "$work/cancelled/postProcessing/collapse"; exit 1; }
check_same_columns 0.001 "retried" "$work/cancelled" "$work/whole" 'H(c=0.5)' 'L(c=0.5)'

# 4. two MPI ranks through srun
generate_case "$1" "$work/ranks2" "${short[@]}"
collapse run "$work/ranks2" "${slurm[@]}" --ranks 2 > "$work/ranks2.out" 2>&1 \
    || { cat "$work/ranks2.out"; tail -30 "$work/ranks2/log.solver"; exit 1; }
[ -d "$work/ranks2/processor1" ] || { echo "not decomposed"; exit 1; }
for t in 0.1 0.2; do
    [ -f "$work/ranks2/$t/c" ] || { echo "time $t not reconstructed:"; ls "$work/ranks2"; exit 1; }
done
grep -q "^nProcs : 2" "$work/ranks2/log.solver" || { echo "not run on 2 ranks"; exit 1; }
check_same_columns 0.01 "on 2 ranks" "$work/ranks2" "$work/a" 'H(c=0.5)' 'L(c=0.5)'

# 5. a 2-rank task stopped by scancel before its times were gathered
#    resumes serially from its latest time, and on 2 ranks again after that
generate_case "$1" "$work/switch" "${long[@]}"
collapse run "$work/switch" "${slurm[@]}" --ranks 2 > "$work/switch1.out" 2>&1 &
follower=$!
for _ in $(seq 1 1200); do
    [ -f "$work/switch/processor1/0.2/uniform/time" ] && break
    sleep 0.1
done
scancel "$(sed -n 's/^job=//p' "$work/switch/run-state")"
wait $follower || true
check_rank_switch_resume "$work/switch" "$work/whole" "${slurm[@]}"

# 6. two drivers started together on one case: one submits and follows it,
#    the other leaves it alone, names the holder and exits with status 75
generate_case "$1" "$work/twice" "${short[@]}"
collapse run "$work/twice" "${slurm[@]}" > "$work/twice1.out" 2>&1 & first=$!
collapse run "$work/twice" "${slurm[@]}" > "$work/twice2.out" 2>&1 & second=$!
s1=0; wait $first || s1=$?
s2=0; wait $second || s2=$?
statuses=$(printf '%s\n' "$s1" "$s2" | sort | paste -sd' ')
[ "$statuses" = "0 75" ] || { echo "exit statuses $statuses, not 0 and 75"; cat "$work/twice1.out" "$work/twice2.out"; exit 1; }
[ "$(cat "$work/twice1.out" "$work/twice2.out" | grep -c 'submitted 1 run as job array')" = 1 ] \
    || { echo "not exactly one driver submitted the run:"; cat "$work/twice1.out" "$work/twice2.out"; exit 1; }
grep -qh "twice: in use by pid [0-9]* on .* since .* UTC" "$work/twice1.out" "$work/twice2.out" \
    || { echo "the second driver did not name the holder"; cat "$work/twice1.out" "$work/twice2.out"; exit 1; }
[ "$(grep -c '^Starting time loop' "$work/twice/log.solver")" = 1 ] || { echo "the solver ran more than once"; exit 1; }
