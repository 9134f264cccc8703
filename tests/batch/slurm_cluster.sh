#!/bin/sh
# A one-node Slurm cluster for the tests, from Debian's slurm-wlm and munge, with no systemd: the
# daemons run as root from a private folder with their own munge key, loopback addresses and
# private ports, and are stopped by `stop`.
#   slurm_cluster.sh start DIR    prints the SLURM_CONF to export; exit 77 when Slurm is absent
#   slurm_cluster.sh stop DIR
set -eu
ACTION="$1"
DIR="$2"
if [ "$ACTION" = stop ]; then
  for pidfile in "$DIR/slurmd.pid" "$DIR/slurmctld.pid" "$DIR/munged.pid"; do
    [ -f "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
  done
  sleep 1
  exit 0
fi
for tool in munged slurmctld slurmd sbatch scontrol; do
  command -v "$tool" >/dev/null 2>&1 || PATH="$PATH:/usr/sbin"
  command -v "$tool" >/dev/null 2>&1 || { echo "slurm_cluster.sh: $tool absent" >&2; exit 77; }
done
mkdir -p "$DIR/state" "$DIR/spool" "$DIR/munge"
chmod 700 "$DIR/munge"
dd if=/dev/urandom of="$DIR/munge/munge.key" bs=1024 count=1 2>/dev/null
chmod 600 "$DIR/munge/munge.key"
munged --force --key-file="$DIR/munge/munge.key" --socket="$DIR/munge/munge.socket" \
  --pid-file="$DIR/munged.pid" --log-file="$DIR/munged.log" --seed-file="$DIR/munge/seed"
# Ports below Linux's ephemeral range (32768 and up, where other connections may hold them), from the
# folder's name so that two test runs on one machine do not meet; when a daemon still finds its
# port taken, the next pair is tried.
BASE=$(( 12000 + $(echo "$DIR" | cksum | cut -d' ' -f1) % 18000 ))
CPUS=$(nproc)
MEM_MB=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 512 ))
export SLURM_CONF="$DIR/slurm.conf"

write_conf() {  # write_conf PORT
  cat > "$SLURM_CONF" <<CONF
ClusterName=hamilton-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$1
SlurmdPort=$(( $1 + 1 ))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$DIR/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/jobcomp.txt
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
ReturnToService=2
MinJobAge=3600
NodeName=hamilton-node NodeHostname=localhost NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=test Nodes=hamilton-node Default=YES MaxTime=INFINITE State=UP
CONF
}

stop_daemons() {
  for pidfile in "$DIR/slurmd.pid" "$DIR/slurmctld.pid"; do
    [ -f "$pidfile" ] && kill "$(cat "$pidfile")" 2>/dev/null || true
    rm -f "$pidfile"
  done
  sleep 1
}

# Starts the controller and the node on PORT, PORT + 1; 0 when the node is idle within 120 s (a
# loaded machine starts the daemons slowly), 2 when a port was taken, 1 otherwise.
start_daemons() {
  write_conf "$1"
  rm -f "$DIR/slurmctld.log" "$DIR/slurmd.log"
  slurmctld -i -f "$SLURM_CONF"
  slurmd -N hamilton-node -f "$SLURM_CONF"
  i=0
  until scontrol show node hamilton-node 2>/dev/null | grep -q "State=IDLE"; do
    if grep -qs "Address already in use" "$DIR/slurmctld.log" "$DIR/slurmd.log"; then return 2; fi
    i=$((i + 1))
    [ "$i" -gt 240 ] && return 1
    sleep 0.5
  done
  return 0
}

for attempt in 0 1 2 3 4; do
  status=0
  start_daemons $(( BASE + 2 * attempt )) || status=$?
  [ "$status" -eq 0 ] && { echo "$SLURM_CONF"; exit 0; }
  stop_daemons
  [ "$status" -eq 2 ] || break
done
echo "slurm_cluster.sh: the node did not come up; logs:" >&2
tail -n 20 "$DIR/slurmctld.log" "$DIR/slurmd.log" >&2 || true
exit 1
