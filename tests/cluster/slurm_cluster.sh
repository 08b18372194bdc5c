#!/usr/bin/env bash
# A throw-away one-node Slurm cluster (slurmctld, slurmd, munged from Debian's packages), all
# of it under one temporary folder: configuration, state, spool, logs, the munge key and
# socket; on 127.0.0.1 with ports of its own. Sourced by the cluster tests:
#   slurm_cluster_start DIR   starts it (exports SLURM_CONF; the client commands use it)
#   slurm_cluster_stop        stops every daemon it started (by pid) and waits for them
# The caller sets `trap slurm_cluster_stop EXIT` so that nothing is left running on failure.
# Needs root (SlurmUser=root runs the jobs) and the packages slurmctld slurmd slurm-client
# munge (`make deps` installs them).

SLURM_CLUSTER_PIDS=()

slurm_cluster_fail() {
  echo "cluster: $*" >&2
  return 1
}

slurm_cluster_check_tools() {
  local missing=()
  for tool in munged slurmctld slurmd sbatch squeue scontrol sinfo; do
    command -v "$tool" >/dev/null 2>&1 || [ -x "/usr/sbin/$tool" ] || missing+=("$tool")
  done
  if [ ${#missing[@]} -gt 0 ]; then
    slurm_cluster_fail "missing: ${missing[*]} — the Debian packages slurmctld slurmd slurm-client munge provide them; 'make deps' (tools/deps.sh) installs them"
    return 1
  fi
  if [ "$(id -u)" -ne 0 ]; then
    slurm_cluster_fail "the throw-away Slurm runs its jobs as SlurmUser=root: run this test as root"
    return 1
  fi
  # Debian 12's slurmd (22.05) initialises its cgroup plugin even with proctrack/linuxproc and
  # task/none, and exits ("No filesystem mounted on /sys/fs/cgroup") when no cgroup file system
  # is mounted there: true of every booted Debian 12 and container, not of a bare chroot.
  if ! grep -qs ' /sys/fs/cgroup ' /proc/mounts; then
    slurm_cluster_fail "no cgroup file system is mounted on /sys/fs/cgroup, and slurmd (22.05) will not start without one (in a chroot: mount --rbind /sys/fs/cgroup CHROOT/sys/fs/cgroup)"
    return 1
  fi
}

# A free TCP port on 127.0.0.1 at or above $1 (bash's /dev/tcp: a refused connection is free).
slurm_cluster_free_port() {
  local p=$1
  while (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null; do p=$((p + 1)); done
  echo "$p"
}

slurm_cluster_start() {
  local dir=$1
  PATH=$PATH:/usr/sbin
  slurm_cluster_check_tools || return 1
  SLURM_CLUSTER_DIR=$dir
  mkdir -p "$dir"/{munge,state,spool,log}
  # munged wants its socket folder reachable by everyone and its key readable by itself only.
  chmod 755 "$dir" "$dir/munge"
  head -c 1024 /dev/urandom > "$dir/munge/munge.key"
  chmod 600 "$dir/munge/munge.key"
  munged --foreground --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" \
    > "$dir/log/munged.out" 2>&1 &
  SLURM_CLUSTER_PIDS+=($!)
  local ctld_port slurmd_port
  ctld_port=$(slurm_cluster_free_port $((27000 + RANDOM % 2000)))
  slurmd_port=$(slurm_cluster_free_port $((ctld_port + 1)))
  SLURM_CLUSTER_NODE=rotcheck-node
  # cred_expire: a requeued job may start again only this many seconds after the requeue
  # (Slurm's guard against the old run's late completion message being taken for the new
  # run's); the default, 120 s, would make the requeue test wait two minutes. sched_interval:
  # the main scheduling loop, which starts such a job once its begin time has passed, runs every
  # second instead of every 60 s.
  cat > "$dir/slurm.conf" <<CONF
ClusterName=rotcheck-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket,cred_expire=10
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
DependencyParameters=kill_invalid_depend
ReturnToService=2
MpiDefault=none
JobRequeue=1
KillWait=10
MinJobAge=600
InactiveLimit=0
MailProg=/bin/true
NodeName=$SLURM_CLUSTER_NODE NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$SLURM_CLUSTER_NODE Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  local i
  for i in $(seq 100); do [ -S "$dir/munge/munge.socket" ] && break; sleep 0.05; done
  [ -S "$dir/munge/munge.socket" ] || { cat "$dir/munge/munged.log" "$dir/log/munged.out" >&2; slurm_cluster_fail "munged did not start"; return 1; }
  slurmctld -D -c -f "$SLURM_CONF" > "$dir/log/slurmctld.out" 2>&1 &
  SLURM_CLUSTER_PIDS+=($!)
  slurmd -D -N "$SLURM_CLUSTER_NODE" -f "$SLURM_CONF" > "$dir/log/slurmd.out" 2>&1 &
  SLURM_CLUSTER_PIDS+=($!)
  for i in $(seq 200); do
    [ "$(sinfo -h -n "$SLURM_CLUSTER_NODE" -o %t 2>/dev/null)" = idle ] && return 0
    sleep 0.1
  done
  tail -n 20 "$dir"/log/slurmctld.log "$dir"/log/slurmd.log "$dir"/log/*.out >&2 2>/dev/null
  slurm_cluster_fail "the node did not become idle within 20 s (logs above)"
}

# Stops the daemons (slurmd, slurmctld, munged: the reverse of their start), by pid, and
# waits for each (they are this shell's children, so none is left as a zombie); SIGKILL
# after 10 s. Idempotent.
slurm_cluster_stop() {
  local i pid
  for ((i = ${#SLURM_CLUSTER_PIDS[@]} - 1; i >= 0; i--)); do
    pid=${SLURM_CLUSTER_PIDS[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 100); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
  SLURM_CLUSTER_PIDS=()
}
