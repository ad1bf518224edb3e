#!/usr/bin/env bash
# A single-node Slurm on this machine for the tests: munged, slurmctld and slurmd in the foreground with a
# minimal slurm.conf (proctrack/linuxproc, task/none, no accounting, no systemd, no cgroups), all state in
# one folder. Source it, then: slurm_start DIR; ...sbatch/squeue with SLURM_CONF=DIR/slurm.conf...; slurm_stop.
# Slurm's daemons listen on every interface: call it inside a network namespace of its own with only the
# loopback (scripts/slurm_study_test.sh does: unshare --net), so nothing outside this machine can reach them.

slurm_pids=()

# Inside `unshare --net`: the loopback up, with one more address on it, because getaddrinfo (AI_ADDRCONFIG,
# which Slurm asks for) resolves nothing, not even 127.0.0.1, on a machine whose only IPv4 address is 127.0.0.1.
slurm_private_network() {
  ip link set lo up
  ip addr add 10.254.254.1/32 dev lo
}

slurm_start() {
  local dir=$1
  rm -rf "$dir"
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
  chmod 0700 "$dir/munge"
  local host
  host=$(hostname -s)
  mungekey --create --keyfile "$dir/munge/munge.key" --force
  chmod 0600 "$dir/munge/munge.key"
  munged --foreground --force --socket "$dir/munge/munge.socket" --key-file "$dir/munge/munge.key" \
    --pid-file "$dir/munge/munged.pid" --log-file "$dir/munge/munged.log" --seed-file "$dir/munge/munged.seed" \
    >"$dir/munge/munged.out" 2>&1 &
  slurm_pids+=($!)
  cat >"$dir/slurm.conf" <<CONF
ClusterName=stylet-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=16817
SlurmdPort=16818
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=stylet Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  for i in $(seq 50); do [ -S "$dir/munge/munge.socket" ] && break; sleep 0.1; done
  slurmctld -D -i -f "$SLURM_CONF" >"$dir/slurmctld.out" 2>&1 &
  slurm_pids+=($!)
  slurmd -D -f "$SLURM_CONF" >"$dir/slurmd.out" 2>&1 &
  slurm_pids+=($!)
  for i in $(seq 150); do
    if [ "$(sinfo -h -o %T 2>/dev/null)" = "idle" ]; then
      echo "slurm: node $host idle (state in $dir)"
      return 0
    fi
    sleep 0.2
  done
  echo "slurm: the node did not become idle in 30 s" >&2
  tail -n 20 "$dir"/*.log "$dir"/*.out "$dir"/munge/munged.log >&2 || true
  return 1
}

slurm_stop() {
  local pid
  for pid in "${slurm_pids[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  for pid in "${slurm_pids[@]}"; do wait "$pid" 2>/dev/null || true; done
  slurm_pids=()

# Inside `unshare --net`: the loopback up, with one more address on it, because getaddrinfo (AI_ADDRCONFIG,
# which Slurm asks for) resolves nothing, not even 127.0.0.1, on a machine whose only IPv4 address is 127.0.0.1.
slurm_private_network() {
  ip link set lo up
  ip addr add 10.254.254.1/32 dev lo
}
}
