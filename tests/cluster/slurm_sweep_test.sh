#!/usr/bin/env bash
# cluster.slurm_sweep (label cluster): a real, throw-away one-node Slurm (slurm_cluster.sh)
# runs a small drift sweep exactly as a user would — `rotcheck study drift --plan slurm`, then
# slurm/submit.sh: a job array of 4 shards and the merge + report job after it (afterok) —
# and while shard 2 runs it is requeued (`scontrol requeue`: SIGTERM, then the task runs
# again). Checks:
#   * the requeued task resumed from its checkpoint (its log: "resuming from step S of family F")
#     and was interrupted by SIGTERM with its checkpoint kept;
#   * the merged drift.csv and drift_fits.csv are the bytes of the unsharded run on this
#     machine, drift.json too apart from its `run` object; the report was rendered;
#   * every job completed; no daemon is left (the trap stops them, on failure too).
# Usage: slurm_sweep_test.sh ROTCHECK   (KEEP=1 keeps the temporary folder for a look)
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/slurm_cluster.sh"
ROTCHECK=$(readlink -f "${1:?usage: slurm_sweep_test.sh ROTCHECK}")
t_start=$(date +%s.%N)
T=$(mktemp -d /tmp/rotcheck-cluster.XXXXXX)
fail() {
  echo "FAIL: $*" >&2
  for f in "$T"/sweep/slurm/logs/*.log "$T"/cluster/log/slurmctld.log "$T"/cluster/log/slurmd.log; do
    [ -f "$f" ] && { echo "--- $f (last lines)" >&2; tail -n 15 "$f" >&2; }
  done
  exit 1
}
finish() {
  slurm_cluster_stop
  local left
  left=$(pgrep -a -f "$T/slurm.conf" || true)
  [ -n "$left" ] && echo "FAIL: daemons left running: $left" >&2
  if [ "${KEEP:-0}" = 1 ]; then echo "kept $T"; else rm -rf "$T"; fi
}
trap finish EXIT
cd "$T" || exit 1

slurm_cluster_start "$T/cluster" || fail "the cluster did not start"
t_up=$(date +%s.%N)

# The sweep (the quick preset: 8 chain families of 2 000 steps) and the same sweep unsharded.
sweep=(study drift --preset quick --no-progress)
"$ROTCHECK" "${sweep[@]}" --out "$T/whole" > /dev/null || fail "the unsharded run failed"
"$ROTCHECK" "${sweep[@]}" --plan slurm --shards 4 --cpus-per-task 1 --time 00:05:00 --out "$T/sweep" > "$T/plan.txt" ||
  fail "--plan slurm failed: $(cat "$T/plan.txt")"
grep -q "submit.sh" "$T/plan.txt" || fail "--plan slurm does not say how to submit: $(cat "$T/plan.txt")"

# Shard 2 sleeps after each of its checkpoints (a test hook) so that it can be caught mid-run.
export ROTCHECK_TEST_SLOW_SHARD=2:60
submitted=$(sh "$T/sweep/slurm/submit.sh") || fail "submit.sh failed: $submitted"
unset ROTCHECK_TEST_SLOW_SHARD
read -r jid mid < <(echo "$submitted" | sed -n 's/.*array job \([0-9]*\).*merge as job \([0-9]*\).*/\1 \2/p')
[ -n "${jid:-}" ] && [ -n "${mid:-}" ] || fail "cannot read the job ids from: $submitted"

# Requeue shard 2 once it has written a checkpoint.
for _ in $(seq 300); do
  ls "$T"/sweep/shards/2/.checkpoint/family-*.json > /dev/null 2>&1 && break
  sleep 0.1
done
ls "$T"/sweep/shards/2/.checkpoint/family-*.json > /dev/null 2>&1 || fail "shard 2 wrote no checkpoint within 30 s"
sleep 0.5
scontrol requeue "${jid}_2" || fail "scontrol requeue ${jid}_2 failed"
t_requeue=$(date +%s.%N)
# The requeued task waits cred_expire (10 s, slurm_cluster.sh) before it may start again: the
# test does not shorten that (scontrol update StartTime=now once raced the first run's late
# completion, which Slurm then took for the second run's: FAILED NonZeroExitCode).

# Wait for the merge job (squeue -t all keeps finished jobs: MinJobAge=600).
state=""
for _ in $(seq 900); do
  state=$(squeue -h -t all -j "$mid" -o %T 2> /dev/null)
  case "$state" in
    COMPLETED | FAILED | CANCELLED | TIMEOUT | OUT_OF_MEMORY | NODE_FAIL) break ;;
  esac
  sleep 0.1
done
t_done=$(date +%s.%N)
squeue -h -t all -o '%i %T %r' > "$T/jobs.txt" 2>&1
[ "$state" = COMPLETED ] || fail "the merge job ended as '${state:-unknown}'; jobs: $(tr '\n' ';' < "$T/jobs.txt")"
grep -v ' COMPLETED ' "$T/jobs.txt" && fail "not every job completed: $(tr '\n' ';' < "$T/jobs.txt")"

# The requeued shard: stopped by SIGTERM with its checkpoint kept, then resumed from it.
log2="$T/sweep/slurm/logs/shard-2.log"
grep -q "restart 1" "$log2" || fail "shard 2 did not run a second time (log: $(tr '\n' '|' < "$log2"))"
grep -q "interrupted (SIGTERM)" "$log2" || fail "shard 2's first run does not say it was interrupted by SIGTERM"
resumed=$(grep "resuming from step [0-9]* of family [0-9]*" "$log2" | head -n 3)
[ -n "$resumed" ] || fail "the requeued shard 2 did not resume from a checkpoint (log: $(tr '\n' '|' < "$log2"))"
[ -d "$T/sweep/shards/2/.checkpoint" ] && fail "shard 2's checkpoint folder is left after it finished"

# The merged bytes against the unsharded run.
for f in drift.csv drift_fits.csv; do
  cmp -s "$T/whole/$f" "$T/sweep/$f" || fail "$f of the Slurm sweep differs from the unsharded run"
done
# drift.json: "run" is its last key (ordered JSON, 2 spaces): equal up to it.
without_run() { sed '/^  "run": {/,$d' "$1"; }
[ "$(without_run "$T/whole/drift.json")" = "$(without_run "$T/sweep/drift.json")" ] ||
  fail "drift.json of the Slurm sweep differs from the unsharded run's (apart from run): $(diff <(without_run "$T/whole/drift.json") <(without_run "$T/sweep/drift.json") | head -n 5)"
grep -q '"merged_from"' "$T/sweep/drift.json" || fail "the sweep's drift.json was not written by the merge"
[ -s "$T/sweep/report/index.html" ] || fail "the merge job wrote no report ($T/sweep/report/index.html)"

t_end=$(date +%s.%N)
echo "cluster: PASS — 4 shards + merge on a one-node Slurm; shard 2 requeued and resumed:"
echo "$resumed" | sed 's/^/  /'
awk -v a="$t_start" -v b="$t_up" -v c="$t_requeue" -v d="$t_done" -v e="$t_end" \
  'BEGIN { printf "cluster: timings: cluster up %.1f s, submit to requeue %.1f s, requeue to merge done %.1f s, total %.1f s\n", b - a, c - b, d - c, e - a }'
