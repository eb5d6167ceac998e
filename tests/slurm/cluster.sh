#!/usr/bin/env bash
# A one-node Slurm cluster of this machine in DIR, on private ports, for the Slurm test
# (tests/regression/slurm_test.cpp): munged, slurmctld and slurmd from Debian's packages with a
# minimal slurm.conf; DIR/env holds the SLURM_CONF that clients (sbatch, sinfo) need.
#   tests/slurm/cluster.sh start DIR      (returns once the node is idle)
#   tests/slurm/cluster.sh stop DIR
set -euo pipefail
command="$1"
dir="$2"

stop() {
  for daemon in slurmd slurmctld munged; do
    [ -f "$dir/$daemon.pid" ] && kill "$(cat "$dir/$daemon.pid")" 2>/dev/null || true
  done
  for daemon in slurmd slurmctld munged; do
    for _ in $(seq 50); do
      [ -f "$dir/$daemon.pid" ] && kill -0 "$(cat "$dir/$daemon.pid")" 2>/dev/null || break
      sleep 0.1
    done
  done
}

case "$command" in
start)
  mkdir -p "$dir/spool" "$dir/state" "$dir/log"
  chmod 700 "$dir"
  host="$(hostname -s)"
  # private ports, from the process id: two clusters of two test runs do not meet
  port=$((20000 + ($$ % 2000) * 2))
  head -c 1024 /dev/urandom > "$dir/munge.key"
  chmod 400 "$dir/munge.key"
  # (the daemons read nothing: their standard input is not the caller's)
  munged --force --key-file="$dir/munge.key" --socket="$dir/munge.socket" \
    --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge.seed" \
    </dev/null
  cat > "$dir/slurm.conf" <<CONF
ClusterName=testbed
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MailProg=/bin/true
NodeName=$host CPUs=$(nproc) RealMemory=2000 State=UNKNOWN
PartitionName=testbed Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  echo "export SLURM_CONF=$dir/slurm.conf" > "$dir/env"
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -f "$SLURM_CONF" </dev/null
  slurmd -f "$SLURM_CONF" </dev/null
  for _ in $(seq 300); do
    if sinfo -h -o %t 2>/dev/null | grep -q idle; then exit 0; fi
    sleep 0.2
  done
  echo "the Slurm node did not come up; its logs:" >&2
  tail -n 20 "$dir"/log/* >&2 || true
  stop
  exit 1
  ;;
stop)
  stop
  ;;
*)
  echo "usage: $0 start|stop DIR" >&2
  exit 2
  ;;
esac
