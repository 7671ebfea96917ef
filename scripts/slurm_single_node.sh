#!/usr/bin/env bash
# Start a real single-node SLURM cluster on this machine (for tests/test_slurm.py).
#
#   sudo scripts/slurm_single_node.sh          # install if missing, configure, start
#   sudo scripts/slurm_single_node.sh stop     # stop the daemons this script started
#
# Needs root (apt-get, munge key, daemons).  Installs Debian's slurm-wlm and munge
# with apt-get when they are missing; writes a minimal slurm.conf for this one node
# (no accounting, cons_tres, one partition "debug") to its default place
# /etc/slurm/slurm.conf, so that sbatch, squeue and the srun inside each job find
# it without SLURM_CONF; starts munged, slurmctld and slurmd and waits until the
# node is idle.  Idempotent: a second run with the daemons up does nothing.
set -euo pipefail

CONF_DIR=/etc/slurm
STATE=/var/lib/gaitlab-slurm
RUN=/run/gaitlab-slurm

die() { echo "slurm_single_node: $*" >&2; exit 1; }
[ "$(id -u)" = 0 ] || die "must run as root (installs packages and starts daemons)"

stop() {
    for name in slurmd slurmctld munged; do
        if [ -f "$RUN/$name.pid" ]; then
            kill "$(cat "$RUN/$name.pid")" 2>/dev/null || true
            rm -f "$RUN/$name.pid"
        fi
    done
}
if [ "${1:-start}" = stop ]; then stop; exit 0; fi
[ "${1:-start}" = start ] || die "unknown command '$1'; valid: start, stop"

if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends slurm-wlm munge >/dev/null
fi

mkdir -p "$CONF_DIR" "$STATE/ctld" "$STATE/d" "$RUN" /var/log/slurm /run/munge /var/lib/munge /var/log/munge /etc/munge
host=$(hostname -s)
cpus=$(nproc)
mem=$(( $(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 - 256 ))

# munge: a key (created once) and the daemon, as root (its --force: we run as root)
[ -s /etc/munge/munge.key ] || { dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null; chmod 400 /etc/munge/munge.key; }
if ! munge -n </dev/null >/dev/null 2>&1; then
    munged --force --pid-file="$RUN/munged.pid" 2>/dev/null || munged --force
    [ -f "$RUN/munged.pid" ] || pgrep -n -x munged >"$RUN/munged.pid"
fi
for _ in $(seq 50); do munge -n </dev/null >/dev/null 2>&1 && break; sleep 0.1; done
munge -n </dev/null >/dev/null 2>&1 || die "munged did not start"

# the configuration for this one node; rewritten only when it changes
conf=$(cat <<EOF
# written by gaitlab scripts/slurm_single_node.sh: one node, no accounting
ClusterName=gaitlab
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SchedulerType=sched/backfill
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/d
SlurmctldPidFile=$RUN/slurmctld.pid
SlurmdPidFile=$RUN/slurmd.pid
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
)
if [ ! -f "$CONF_DIR/slurm.conf" ] || [ "$(cat "$CONF_DIR/slurm.conf")" != "$conf" ]; then
    printf '%s\n' "$conf" >"$CONF_DIR/slurm.conf"
    stop_daemons=1
fi
running() { [ -f "$RUN/$1.pid" ] && kill -0 "$(cat "$RUN/$1.pid")" 2>/dev/null; }
if [ "${stop_daemons:-0}" = 1 ]; then
    for name in slurmd slurmctld; do running "$name" && kill "$(cat "$RUN/$name.pid")" && sleep 1; done
fi
running slurmctld || slurmctld
running slurmd || slurmd

for _ in $(seq 100); do
    state=$(sinfo -h -n "$host" -o %t 2>/dev/null || true)
    case "$state" in idle*|mix*|alloc*) echo "slurm_single_node: node $host is $state"; exit 0 ;; esac
    [ "$state" = "down" ] || [ "$state" = "drain" ] && scontrol update nodename="$host" state=resume 2>/dev/null || true
    sleep 0.2
done
die "node $host did not become idle (state '${state:-none}'); see /var/log/slurm/"
