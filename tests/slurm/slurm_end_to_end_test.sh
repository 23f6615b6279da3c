#!/usr/bin/env bash
# `saferpath slurm` on a real Slurm cluster (scripts/slurm-cluster, started by scripts/test):
# the smoke experiment as 4 array tasks and a dependent merge job; the merged records must equal
# a single-machine run's byte for byte. Then a failed shard (its folder locked by another
# process) makes --wait cancel the merge and name it, and resubmitting that shard alone, with
# the merge after it, finishes the folder.
# Usage: slurm_end_to_end_test.sh SAFERPATH SOURCE_DIR WORK_DIR. Exit 77 (skipped) without a cluster.
set -euo pipefail
cli=$1 src=$2 work=$3
if [[ -z ${SLURM_CONF:-} ]] || ! sinfo -h >/dev/null 2>&1; then
  echo "SKIPPED: no Slurm cluster here (SLURM_CONF unset or sinfo fails; scripts/test starts one with scripts/slurm-cluster start)"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
experiment=$src/configs/experiments/smoke_corridor.yaml
fail() {
  echo "FAILED: $*"
  for f in "$work"/*.log "$work"/*/slurm/logs/*.out; do [[ -f $f ]] && { echo "== $f"; cat "$f"; }; done
  exit 1
}

# 1. Four shards through the scheduler, merged by the dependent job.
"$cli" slurm "$experiment" --shards 4 --out "$work/cluster" --time 10:00 --wait >"$work/submit.log" 2>&1 ||
  fail "saferpath slurm --wait exited $?"
grep -q "submitted array job" "$work/submit.log" || fail "no submission line"
"$cli" run "$experiment" --out "$work/single" --quiet >"$work/single.log" 2>&1 || fail "the single-machine run failed"
cmp "$work/cluster/trials.jsonl" "$work/single/trials.jsonl" || fail "merged trials.jsonl differs from the single run's"
cmp "$work/cluster/trials.csv" "$work/single/trials.csv" || fail "merged trials.csv differs from the single run's"
for k in 0 1 2 3; do
  grep -q "shard $k/4" "$work/cluster/slurm/logs/shard_$k.out" || fail "shard $k did not run as array task $k"
done
grep -q '"merged_shards"' "$work/cluster/manifest.json" || fail "the manifest lists no shards"

# 2. Shard 1 cannot take its folder's lock: the merge is cancelled and the shard named.
mkdir -p "$work/failing/shards/1"
touch "$work/holding"
# -o: the lock stays with flock itself (not the waiting child), so it goes when `holding` does.
flock -o "$work/failing/shards/1/.lock" bash -c "while [ -e '$work/holding' ]; do sleep 0.2; done" &
holder=$!
trap 'rm -f "$work/holding"' EXIT
sleep 0.5
status=0
"$cli" slurm "$experiment" --shards 4 --out "$work/failing" --time 10:00 --wait >"$work/failing.log" 2>&1 || status=$?
[[ $status -eq 4 ]] || fail "a failed shard gave exit $status, not 4"
grep -q "shards 1 did not finish, so the merge job was cancelled" "$work/failing.log" || fail "the failed shard is not named"
[[ ! -f $work/failing/trials.jsonl ]] || fail "a merge ran without shard 1"
rm -f "$work/holding"
wait $holder 2>/dev/null || true

# 3. Shard 1 alone, then the merge after it: the folder is complete and equals the single run.
id=$(sbatch --parsable --array=1 "$work/failing/slurm/shards.sbatch")
merge_id=$(sbatch --parsable --dependency=afterok:"${id%%;*}" "$work/failing/slurm/merge.sbatch")
for _ in $(seq 300); do  # until the merge has left the queue (a failed shard 1 would leave it pending)
  squeue -h -o %F | grep -qx "${merge_id%%;*}" || break
  sleep 1
done
scancel "${merge_id%%;*}" 2>/dev/null || true
cmp "$work/failing/trials.jsonl" "$work/single/trials.jsonl" || fail "after the resubmission trials.jsonl differs"
echo "slurm end-to-end: 4 shards merged = single run; a failed shard resubmitted alone"
rm -rf "$work"
