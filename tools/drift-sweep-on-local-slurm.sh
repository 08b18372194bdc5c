#!/usr/bin/env bash
# The drift sweep of issue 17 through the Slurm path, on this machine: a throw-away one-node
# Slurm (tests/cluster/slurm_cluster.sh, the cluster test's), then for each generator the same
# `rotcheck study drift --plan slurm` + `sh OUT/GEN/slurm/submit.sh` a user of a real cluster
# runs (a job array of shards, then the merge + report job after it), and the cluster stopped
# at the end (an EXIT trap, on failure too). Writes OUT/<generator>/{drift.csv,drift_fits.csv,
# drift.json,report/} and OUT/sweep.json (what ran, its wall time and the jobs' states).
#
#   tools/drift-sweep-on-local-slurm.sh OUT [ROTCHECK]
# Environment: STEPS (10000000), SEEDS (16), SHARDS (16 per generator), GENERATORS
# ("uniform small:0.1 fixed:0.1"), POLICIES (none,exact:1,exact:100,rescale: the four that apply to both representations).
# Needs root and the Slurm packages (make deps). What each generator cost on this project's
# 2-core machine: studies/drift/SWEEP.md (its cost table, from the merged drift.json files).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck source=../tests/cluster/slurm_cluster.sh
. "$here/tests/cluster/slurm_cluster.sh"
OUT=${1:?usage: drift-sweep-on-local-slurm.sh OUT [ROTCHECK]}
mkdir -p "$OUT"
OUT=$(readlink -f "$OUT")
ROTCHECK=$(readlink -f "${2:-$here/build/ci/src/cli/rotcheck}")
STEPS=${STEPS:-10000000}
SEEDS=${SEEDS:-16}
SHARDS=${SHARDS:-16}
GENERATORS=${GENERATORS:-uniform small:0.1 fixed:0.1}
POLICIES=${POLICIES:-none,exact:1,exact:100,rescale}

trap slurm_cluster_stop EXIT
t0=$(date +%s)
started=$(date -u +%Y-%m-%dT%H:%M:%SZ)
rm -rf "$OUT/cluster"
slurm_cluster_start "$OUT/cluster" || { echo "sweep: the cluster did not start" >&2; exit 1; }
merges=()
names=()
for gen in $GENERATORS; do
  name=${gen//:/-}
  names+=("$name")
  "$ROTCHECK" study drift --steps "$STEPS" --scalars float,double,long-double --reps matrix,quaternion \
    --policies "$POLICIES" --seed 1 --seeds "$SEEDS" --generator "$gen" --no-progress \
    --plan slurm --shards "$SHARDS" --cpus-per-task 1 --time 1-00:00:00 --out "$OUT/$name"
  line=$(sh "$OUT/$name/slurm/submit.sh")
  echo "sweep: $gen: $line"
  mid=$(echo "$line" | sed -n 's/.*merge as job \([0-9]*\).*/\1/p')
  [ -n "$mid" ] || { echo "sweep: cannot read the merge job id from: $line" >&2; exit 1; }
  merges+=("$mid")
done

# Wait for every merge job (squeue -t all keeps finished jobs for MinJobAge).
declare -A state
while :; do
  pending=0
  for mid in "${merges[@]}"; do
    s=$(squeue -h -t all -j "$mid" -o %T 2> /dev/null || true)
    # A job that has ended is dropped from squeue after MinJobAge (600 s): then its state is
    # the jobcomp file's (a cancelled merge ends at once and is purged while the rest run).
    if [ -z "$s" ]; then
      s=$(grep "JobId=$mid " "$OUT/cluster/log/jobcomp.txt" 2> /dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | tail -n 1)
      s=${s:-ENDED}
    fi
    state[$mid]=$s
    case "$s" in COMPLETED | FAILED | CANCELLED | TIMEOUT | OUT_OF_MEMORY | NODE_FAIL | ENDED) ;; *) pending=1 ;; esac
  done
  [ $pending = 0 ] && break
  sleep 10
done
squeue -h -t all -o '%i %j %T %M' > "$OUT/jobs.txt" 2>&1 || true
t1=$(date +%s)
ok=true
for mid in "${merges[@]}"; do [ "${state[$mid]}" = COMPLETED ] || ok=false; done
{
  printf '{\n  "what": "drift sweep through the Slurm path on a one-node throw-away Slurm (tools/drift-sweep-on-local-slurm.sh)",\n'
  printf '  "started_utc": "%s",\n  "wall_seconds": %d,\n  "steps": %s,\n  "seeds": %s,\n  "shards_per_generator": %s,\n' \
    "$started" $((t1 - t0)) "$STEPS" "$SEEDS" "$SHARDS"
  printf '  "generators": "%s",\n  "policies": "%s",\n  "node_cpus": %s,\n  "merges": {' "$GENERATORS" "$POLICIES" "$(nproc)"
  for i in "${!merges[@]}"; do printf '%s"%s": "%s"' "$([ "$i" = 0 ] || echo ', ')" "${names[$i]}" "${state[${merges[$i]}]}"; done
  printf '},\n  "all_merges_completed": %s\n}\n' "$ok"
} > "$OUT/sweep.json.tmp" && mv "$OUT/sweep.json.tmp" "$OUT/sweep.json"
echo "sweep: done in $((t1 - t0)) s; merges: $(for m in "${merges[@]}"; do printf '%s=%s ' "$m" "${state[$m]}"; done)"
$ok
