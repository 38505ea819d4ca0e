# shellcheck shell=bash
# A throwaway single-node Slurm cluster for the farm test, sourced by
# slurm_test.sh. Everything lives in $cluster_dir: munge key and socket,
# slurm.conf, state, spool and logs. Nothing is written to /etc, /run or
# /var, systemd is not involved, and the ports are free ones picked at run
# time, so a system Slurm or munge on the same machine is left alone.
#
# What it took (Debian 12, slurm-wlm 22.05.8, munge 0.5.15, as root in a
# container-like VM without systemd or a usable cgroup hierarchy):
# - munged refuses a socket directory that is not executable by all
#   ("Socket is inaccessible"), and wants its key readable by its owner
#   only: key and socket go into separate directories (700 and 755). As
#   root it needs no --force. -F keeps it in the foreground, in our process
#   group, so its PID is ours to stop.
# - Slurm finds that socket through AuthInfo=socket=… (slurm.conf), and
#   every client (sbatch, squeue, scontrol) finds slurm.conf through
#   SLURM_CONF, which we export.
# - No cgroups: ProctrackType=proctrack/linuxproc (tracks a job's processes
#   through the parent chain), TaskPlugin=task/none,
#   JobAcctGatherType=jobacct_gather/none. 22.05 then loads no cgroup plugin
#   and needs no cgroup.conf. No slurmdbd: AccountingStorageType=none.
# - The mpi/pmix "can not load PMIx library" errors both daemons print at
#   start are harmless (MpiDefault=none; nothing uses MPI).
# - Addresses are given explicitly (SlurmctldHost=name(127.0.0.1),
#   NodeAddr=127.0.0.1) so nothing depends on how the host name resolves.
# - select/cons_tres with CR_CPU hands out single CPUs, so a 2-CPU machine
#   runs two array tasks at once.
# - MinJobAge keeps finished jobs visible to `scontrol show job` for the
#   checks after the run (the default, 300 s, would do; 600 is safe).

cluster_dir=${cluster_dir:?set cluster_dir before sourcing slurm_cluster.sh}

# The listening TCP ports (decimal), from /proc so no tool is needed.
listening_ports() {
  local f local_address state
  for f in /proc/net/tcp /proc/net/tcp6; do
    [ -r "$f" ] || continue
    # local_address is ADDR:PORT in hex; state 0A is LISTEN.
    while read -r _ local_address _ state _; do
      [ "$state" = 0A ] && echo $((16#${local_address##*:}))
    done < <(tail -n +2 "$f")
  done
  true
}

# A port in 20000–59999 nobody listens on (and not $1).
free_port() {
  local used port
  used=$(listening_ports)
  while :; do
    port=$((20000 + (RANDOM * 32768 + RANDOM) % 40000))
    [ "$port" != "${1:-}" ] || continue
    grep -qx "$port" <<<"$used" || break
  done
  echo "$port"
}

# Polls "$@" every 0.2 s until it succeeds or $timeout seconds pass.
wait_until() {
  local timeout=$1
  shift
  local deadline=$((SECONDS + timeout))
  until "$@" >/dev/null 2>&1; do
    [ "$SECONDS" -lt "$deadline" ] || return 1
    sleep 0.2
  done
}

munge_works() { munge -n -S "$cluster_dir/munge/socket" | unmunge -S "$cluster_dir/munge/socket"; }
# True when none of the jobs "$@" (default: any job) is pending or running.
queue_empty() {
  local jobs=()
  [ $# -eq 0 ] || jobs=(-j "$(IFS=,; echo "$*")")
  [ -z "$(squeue -h -o %i "${jobs[@]}" 2>/dev/null)" ]
}
node_idle() { [ "$(sinfo -h -n "$cluster_node" -o %T)" = idle ]; }

# Writes slurm.conf and starts munged, slurmctld and slurmd in the
# background, in this shell's process group; their PIDs go to cluster_pids.
cluster_pids=()
cluster_start() {
  cluster_node=$(hostname -s)
  local d=$cluster_dir
  mkdir -p "$d/key" "$d/munge" "$d/state" "$d/spool" "$d/log"
  chmod 755 "$d" "$d/munge"
  chmod 700 "$d/key"
  # 1 KiB of random key, as mungekey makes.
  head -c 1024 /dev/urandom >"$d/key/munge.key"
  chmod 600 "$d/key/munge.key"

  munged -F --socket="$d/munge/socket" --key-file="$d/key/munge.key" \
    --pid-file="$d/munge/munged.pid" --log-file="$d/log/munged.log" \
    --seed-file="$d/munge/seed" >"$d/log/munged.out" 2>&1 &
  cluster_pids+=($!)
  wait_until 20 munge_works || {
    echo "farm: munged did not start" >&2
    return 1
  }

  # The node as slurmd sees it (CPUs, sockets, cores, memory): the first
  # line of `slurmd -C` is a ready NodeName= line.
  local node_line ctld_port slurmd_port
  node_line=$(SLURM_CONF=/dev/null slurmd -C 2>/dev/null | head -n 1)
  case $node_line in
    "NodeName=$cluster_node "*) ;;
    *)
      echo "farm: unexpected 'slurmd -C' output: $node_line" >&2
      return 1
      ;;
  esac
  ctld_port=$(free_port)
  slurmd_port=$(free_port "$ctld_port")
  cat >"$d/slurm.conf" <<EOF
ClusterName=pathcastfarm
SlurmctldHost=$cluster_node(127.0.0.1)
SlurmUser=$(id -un)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$d/munge/socket
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
MailProg=/bin/true
ReturnToService=2
MinJobAge=600
KillWait=5
SlurmctldDebug=info
SlurmdDebug=info
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=farmtest Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$d/slurm.conf

  slurmctld -D >"$d/log/slurmctld.out" 2>&1 &
  cluster_pids+=($!)
  slurmd -D >"$d/log/slurmd.out" 2>&1 &
  cluster_pids+=($!)
  wait_until 60 node_idle || {
    echo "farm: the node did not come up idle within 60 s" >&2
    return 1
  }
  echo "farm: cluster up: node $cluster_node, slurmctld :$ctld_port, slurmd :$slurmd_port, $d" >&2
}

# Stops one child: SIGTERM, up to 10 s, then SIGKILL; reaps it.
stop_pid() {
  local pid=$1 i state
  kill -TERM "$pid" 2>/dev/null || return 0
  for ((i = 0; i < 50; i++)); do
    state=$(ps -o stat= -p "$pid" 2>/dev/null || true)
    case $state in '' | Z*) break ;; esac
    sleep 0.2
  done
  case $state in '' | Z*) ;; *) kill -KILL "$pid" 2>/dev/null || true ;; esac
  wait "$pid" 2>/dev/null || true
}

# Cancels what is left of the jobs, stops slurmd, slurmctld and munged (in
# that order, by PID), then kills any straggler of this cluster: slurmstepd
# and job processes are not our children, but they all carry our SLURM_CONF
# in their environment, which identifies them exactly.
cluster_stop() {
  local ids i pid
  if [ -n "${SLURM_CONF:-}" ] && [ ${#cluster_pids[@]} -ge 3 ]; then
    ids=$(squeue -h -o %A 2>/dev/null || true)
    if [ -n "$ids" ]; then
      # shellcheck disable=SC2086 # one id per word
      scancel $ids 2>/dev/null || true
      wait_until 15 queue_empty || true
    fi
  fi
  for ((i = ${#cluster_pids[@]} - 1; i >= 0; i--)); do
    stop_pid "${cluster_pids[i]}"
  done
  cluster_pids=()
  # Unset first, or the scan would find the scanning processes themselves.
  unset SLURM_CONF
  grep -lsaF "SLURM_CONF=$cluster_dir/slurm.conf" /proc/[0-9]*/environ | cut -d/ -f3 |
    while read -r pid; do
      echo "farm: killing straggler $pid: $(tr '\0' ' ' <"/proc/$pid/cmdline" 2>/dev/null)" >&2
      kill -KILL "$pid" 2>/dev/null || true
    done || true
}
