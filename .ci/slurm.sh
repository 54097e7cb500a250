#!/usr/bin/env bash
# A one-node Slurm cluster on localhost, for the sweep tests (trainer/tests/sweep.rs).
#
#   .ci/slurm.sh start   installs Debian's slurm-wlm and munge if missing, starts munged (as the
#                        user munge), slurmctld and slurmd (as root), and waits until a job runs
#   .ci/slurm.sh stop    stops the daemons `start` started, by the PIDs it recorded
#
# Everything it writes (configuration aside: /etc/slurm/slurm.conf) lives in $STATE. The
# cluster has one node, `localhost`, with this machine's CPUs, and one default partition.
set -euo pipefail
STATE=${MULTIBRAIN_SLURM_STATE:-/tmp/multibrain-slurm}

start() {
    if ! command -v slurmctld >/dev/null || ! command -v munged >/dev/null; then
        # A fresh machine may have no package lists yet.
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >/dev/null ||
            { apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q slurm-wlm munge >/dev/null; }
    fi
    if [ -f "$STATE/pids" ]; then
        echo "slurm.sh: $STATE/pids exists: a cluster may be running (.ci/slurm.sh stop)" >&2
        exit 1
    fi
    rm -rf "$STATE"
    mkdir -p "$STATE/ctld" "$STATE/d"
    # munged must run as munge, with its run, log and lib directories its own.
    install -d -o munge -g munge -m 0755 /run/munge
    install -d -o munge -g munge -m 0700 /var/log/munge /var/lib/munge /etc/munge
    if [ ! -s /etc/munge/munge.key ]; then
        dd if=/dev/urandom of=/etc/munge/munge.key bs=1024 count=1 status=none
    fi
    chown munge:munge /etc/munge/munge.key
    chmod 0400 /etc/munge/munge.key
    setpriv --reuid=munge --regid=munge --init-groups /usr/sbin/munged -F >"$STATE/munged.out" 2>&1 &
    echo $! >>"$STATE/pids"
    for _ in $(seq 50); do munge -n >/dev/null 2>&1 && break; sleep 0.1; done
    munge -n | unmunge >/dev/null

    mkdir -p /etc/slurm
    cat >/etc/slurm/slurm.conf <<EOF
ClusterName=multibrain-ci
SlurmctldHost=localhost
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
StateSaveLocation=$STATE/ctld
SlurmdSpoolDir=$STATE/d
SlurmctldPidFile=$STATE/slurmctld.pid
SlurmdPidFile=$STATE/slurmd.pid
SlurmctldLogFile=$STATE/slurmctld.log
SlurmdLogFile=$STATE/slurmd.log
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
    /usr/sbin/slurmctld -D -i >"$STATE/slurmctld.out" 2>&1 &
    echo $! >>"$STATE/pids"
    /usr/sbin/slurmd -D -N localhost >"$STATE/slurmd.out" 2>&1 &
    echo $! >>"$STATE/pids"
    for _ in $(seq 100); do
        sinfo -h -o %t 2>/dev/null | grep -qE '^(idle|mix|alloc)' && break
        sleep 0.2
    done
    if ! timeout 60 srun -N1 -n1 hostname >/dev/null; then
        echo "slurm.sh: the cluster does not run jobs; logs in $STATE" >&2
        tail -20 "$STATE"/*.log >&2 || true
        stop
        exit 1
    fi
    echo "slurm.sh: one-node cluster up ($(sinfo -h -o '%P %D %c %t'))"
}

stop() {
    [ -f "$STATE/pids" ] || return 0
    # Reverse order: slurmd, slurmctld, munged.
    for pid in $(tac "$STATE/pids"); do
        kill "$pid" 2>/dev/null || true
        for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
        kill -9 "$pid" 2>/dev/null || true
    done
    rm -f "$STATE/pids"
}

case "${1:-}" in
    start) start ;;
    stop) stop ;;
    *) echo "usage: $0 start|stop" >&2; exit 2 ;;
esac
