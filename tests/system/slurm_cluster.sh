# A real single-node SLURM cluster for the tests (sourced): munged,
# slurmctld and slurmd from Debian's packages, all state in one temporary
# folder, ports of their own, stopped again on exit.
#
#   start_slurm_cluster <dir>   sets SLURM_CONF, waits until the node is idle
#   stop_slurm_cluster          (registered as an EXIT trap by start)
#
# Exits 77 (ctest's skip code) where SLURM is not installed.

slurm_cluster_available() {
    local p
    for p in munged slurmctld slurmd sbatch squeue; do command -v "$p" >/dev/null || return 1; done
}

start_slurm_cluster() {
    if ! slurm_cluster_available; then
        echo "SKIPPED: SLURM is not installed (Debian packages slurmctld slurmd slurm-client munge; scripts/setup installs them)"
        exit 77
    fi
    if [ "$(id -u)" != 0 ]; then
        echo "SKIPPED: starting slurmd needs root"
        exit 77
    fi
    SLURM_TEST_DIR=$1
    rm -rf "$SLURM_TEST_DIR" && mkdir -p "$SLURM_TEST_DIR"/{munge,socket,state,spool,log}
    local d=$SLURM_TEST_DIR host port
    host=$(hostname -s)
    port=$((20000 + RANDOM % 20000))
    chmod 700 "$d/munge" && chmod 755 "$d/socket"
    dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none
    chmod 600 "$d/munge/munge.key"
    munged --force --socket="$d/socket/munge.socket" --key-file="$d/munge/munge.key" \
        --log-file="$d/log/munged.log" --pid-file="$d/munge/munged.pid" --seed-file="$d/munge/seed"
    cat > "$d/slurm.conf" <<CONF
ClusterName=gctest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
AuthInfo=socket=$d/socket/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=pmix
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
NodeName=gcnode NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
    export SLURM_CONF=$d/slurm.conf
    trap stop_slurm_cluster EXIT
    slurmctld
    slurmd -N gcnode
    local _
    for _ in $(seq 1 300); do
        sinfo -h -o %t 2>/dev/null | grep -qx idle && return 0
        sleep 0.2
    done
    echo "the test cluster did not come up:"
    sinfo 2>&1
    tail -20 "$d"/log/*.log
    exit 1
}

stop_slurm_cluster() {
    local d=$SLURM_TEST_DIR f
    for f in "$d/slurmd.pid" "$d/slurmctld.pid" "$d/munge/munged.pid"; do
        [ -f "$f" ] && kill "$(cat "$f")" 2>/dev/null
    done
    return 0
}
