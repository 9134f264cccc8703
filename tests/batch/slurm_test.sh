#!/bin/sh
# A study as a Slurm job array, for real: a one-node cluster (slurm_cluster.sh) runs the script
# `hamilton batch --slurm` writes over four tiny sessions and a broken one. Every good session
# must have its results and a COMPLETED task; the broken one a FAILED task with exit code 2.
#   slurm_test.sh HAMILTON WORK_DIR      (exit 77: Slurm or munge absent, the test is skipped)
set -eu
HAMILTON="$1"
WORK="$2"
HERE="$(cd "$(dirname "$0")" && pwd)"
for tool in munged slurmctld slurmd sbatch; do
  command -v "$tool" >/dev/null 2>&1 || [ -x "/usr/sbin/$tool" ] || {
    echo "slurm_test.sh: skipped: $tool is absent (scripts/install-deps.sh installs slurm-wlm and munge)"
    exit 77; }
done
rm -rf "$WORK" && mkdir -p "$WORK/study"
for seed in 1 2 3 4; do "$HAMILTON" synth --preset tiny --seed "$seed" --out "$WORK/study/s$seed" >/dev/null; done
cp -r "$WORK/study/s1" "$WORK/study/z_broken"
echo "5,nan,1,2" >> "$WORK/study/z_broken/capture/cam_01.csv"

cleanup() { sh "$HERE/slurm_cluster.sh" stop "$WORK/cluster"; }
trap cleanup EXIT
SLURM_CONF="$(sh "$HERE/slurm_cluster.sh" start "$WORK/cluster")"
export SLURM_CONF
PATH="$PATH:/usr/sbin"
"$HAMILTON" batch "$WORK/study" --slurm "$WORK/array.sh" --slurm-cpus 1 --slurm-time-min 10
sbatch --wait "$WORK/array.sh" || true   # the broken task makes sbatch --wait exit non-zero

fail() { echo "slurm_test.sh: FAILED: $*"; cat "$WORK/cluster/jobcomp.txt" 2>/dev/null; exit 1; }
[ -f "$WORK/cluster/jobcomp.txt" ] || fail "no job completion records"
# Task i is the i-th session in name order: s1..s4 are tasks 0..3, z_broken task 4.
for task in 0 1 2 3; do
  grep "ArrayTaskId=$task " "$WORK/cluster/jobcomp.txt" | grep -q "JobState=COMPLETED" ||
    fail "task $task did not complete"
  s="$WORK/study/s$((task + 1))"
  [ -f "$s/results/markers.c3d" ] && [ -f "$s/results/joints.csv" ] && [ -f "$s/results/batch.done" ] ||
    fail "session $s has no results"
done
grep "ArrayTaskId=4 " "$WORK/cluster/jobcomp.txt" | grep "JobState=FAILED" | grep -q "ExitCode=2:0" ||
  fail "the broken session's task is not FAILED with exit code 2"
grep -q "cam_01.csv" "$WORK"/hamilton-*_4.out || fail "the broken task's log does not name the file"
echo "slurm_test.sh: 4 sessions COMPLETED, the broken one FAILED with exit code 2"
