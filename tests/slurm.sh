#!/bin/bash
# `make check-slurm`: RUNNER=slurm on a real, one-node SLURM cluster.
#
# Starts, in a scratch directory and with configuration of its own (nothing
# under /etc is read or changed): munged as user munge (its own key and
# socket), slurmctld and slurmd on localhost (a minimal slurm.conf:
# ProctrackType=proctrack/linuxproc, TaskPlugin=task/none,
# SelectType=select/cons_tres, no cgroup.conf, free ports).  Then
#   make fig3-data SCALE=quick RUNNER=slurm VM_SLURM_WAIT=1
# (6 runs as a job array, the summaries and TSVs as a job after it), and
# compares its sweep.tsv with the one `make -j2 fig3-data SCALE=quick`
# makes without SLURM (and both with data/reference/quick/fig3/).  The
# daemons it started are stopped, and the scratch directory removed, on
# every exit (trap).  Prints "PASS: name" / "FAIL: name" lines and ends with
# "N passed, N failed"; the exit status is 0 only when nothing failed.
# Environment: SAN (1: the sanitizer build), SLURM_TEST_KEEP=1 keeps the
# scratch directory.
set -u
cd "$(dirname "$0")/.."
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES
npass=0 nfail=0
pass() { echo "PASS: slurm.sh:$1"; npass=$((npass + 1)); }
fail() { echo "FAIL: slurm.sh:$1${2:+: $2}"; nfail=$((nfail + 1)); }

for p in munged slurmctld slurmd sbatch squeue scontrol setpriv; do
    if ! command -v $p >/dev/null; then
        fail tools "$p not found (recipes/deps.sh installs slurm-wlm and munge)"; exit 1
    fi
done
if [ "$(id -u)" != 0 ] || ! id munge >/dev/null 2>&1; then
    fail tools "needs root (slurmd) and the user munge"; exit 1
fi

S=$(mktemp -d "${TMPDIR:-/tmp}/vmslurm.XXXXXX")
chmod 755 "$S"
pids=
cleanup() {
    # jobs first (their steps are plain processes under proctrack/linuxproc),
    # then the daemons this script started, by their PIDs
    if [ -n "${SLURM_CONF:-}" ] && [ -n "$pids" ]; then
        for j in $(squeue -h -o %A 2>/dev/null); do scancel "$j" 2>/dev/null; done
        for i in $(seq 20); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.5; done
    fi
    for p in $pids; do kill "$p" 2>/dev/null; done
    for p in $pids; do
        for i in $(seq 20); do kill -0 "$p" 2>/dev/null || break; sleep 0.25; done
        kill -9 "$p" 2>/dev/null
    done
    if [ "${SLURM_TEST_KEEP:-0}" = 1 ]; then echo "  slurm.sh: kept $S"; else rm -rf "$S"; fi
}
trap 'cleanup; echo "$npass passed, $nfail failed"' EXIT
trap 'exit 1' INT TERM

# a free TCP port on localhost
free_port() {
    local p
    for i in $(seq 50); do
        p=$(( 20000 + RANDOM % 20000 ))
        ss -ltn | awk '{ print $4 }' | grep -q ":$p\$" || { echo $p; return; }
    done
    return 1
}

# ---- munge: its own key, socket and files, run as user munge
M=$S/munge
mkdir -p "$M"
head -c 1024 /dev/urandom >"$M/munge.key"
chown -R munge:munge "$M"
chmod 755 "$M"
chmod 400 "$M/munge.key"
setpriv --reuid=munge --regid=munge --init-groups munged -F --key-file="$M/munge.key" \
    --socket="$M/munge.socket" --pid-file="$M/munged.pid" --log-file="$M/munged.log" \
    --seed-file="$M/munged.seed" >"$S/munged.out" 2>&1 &
pids="$pids $!"
for i in $(seq 40); do [ -S "$M/munge.socket" ] && break; sleep 0.25; done
if munge -n -S "$M/munge.socket" | unmunge -S "$M/munge.socket" >/dev/null 2>&1; then pass munged
else fail munged "$(cat "$S/munged.out" "$M/munged.log" 2>/dev/null | tail -5)"; exit 1; fi

# ---- slurm.conf
C=$S/daemons
mkdir -p "$C/state" "$C/spool"
host=$(hostname -s)
node=$(slurmd -C | head -1)
p1=$(free_port) && p2=$(free_port) || { fail ports "no free port"; exit 1; }
cat >"$C/slurm.conf" <<EOF
ClusterName=vmtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$p1
SlurmdPort=$p2
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$M/munge.socket
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$C/state
SlurmdSpoolDir=$C/spool
SlurmctldPidFile=$C/slurmctld.pid
SlurmdPidFile=$C/slurmd.pid
SlurmctldLogFile=$C/slurmctld.log
SlurmdLogFile=$C/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
MinJobAge=600
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$C/slurm.conf
slurmctld -D -f "$SLURM_CONF" >"$S/slurmctld.out" 2>&1 &
pids="$pids $!"
slurmd -D -f "$SLURM_CONF" -N "$host" >"$S/slurmd.out" 2>&1 &
pids="$pids $!"
up=0
for i in $(seq 60); do
    st=$(sinfo -h -n "$host" -o %T 2>/dev/null)
    case $st in idle*|mix*|alloc*) up=1; break ;; esac
    sleep 0.5
done
if [ $up = 1 ]; then pass cluster_up
else fail cluster_up "node state '$st': $(tail -3 "$C/slurmctld.log" "$C/slurmd.log" 2>/dev/null)"; exit 1; fi

# ---- the sweep without and with SLURM
mk() { make --no-print-directory -s SAN="${SAN:-}" SCALE=quick "$@"; }
if mk -j2 fig3-data DATA_DIR="$S/local/data" RUN_DIR="$S/local/runs" >"$S/local.log" 2>&1; then
    pass local_sweep
else fail local_sweep "$(tail -5 "$S/local.log")"; exit 1; fi
t0=$(date +%s)
if mk fig3-data RUNNER=slurm VM_SLURM_WAIT=1 DATA_DIR="$S/viaslurm/data" RUN_DIR="$S/viaslurm/runs" \
       >"$S/submit.log" 2>&1; then
    pass slurm_sweep
else
    fail slurm_sweep "$(tail -5 "$S/submit.log"; cat "$S"/viaslurm/runs/slurm/*/final.log 2>/dev/null | tail -5)"
    exit 1
fi
echo "  slurm.sh: the SLURM sweep took $(( $(date +%s) - t0 )) s"
jd=$(ls -d "$S"/viaslurm/runs/slurm/*/ | head -1)
ntask=$(ls "$jd"/task-*.log 2>/dev/null | wc -l)
[ "$ntask" -ge 4 ] && [ "$(wc -l <"$jd/runs.txt")" = "$ntask" ] &&
    grep -q 'job array' "$S/submit.log" && pass one_task_per_run ||
    fail one_task_per_run "$ntask task logs, $(wc -l <"$jd/runs.txt") runs listed"
# each task made its one run: the run exists and was not made by the final job
grep -q 'bin/vmsim' "$jd/final.log" && fail final_job_simulated_nothing || pass final_job_simulated_nothing
for f in sweep summary; do
    a=$S/local/data/fig3/$f.tsv b=$S/viaslurm/data/fig3/$f.tsv
    if [ -f "$b" ] && diff <(grep -v '^#' "$a") <(grep -v '^#' "$b") >/dev/null; then pass "same_$f"
    else fail "same_$f" "$b differs from the make -j2 one"; fi
done
# the same command again: nothing is missing, so nothing is submitted
mk fig3-data RUNNER=slurm VM_SLURM_WAIT=1 DATA_DIR="$S/viaslurm/data" RUN_DIR="$S/viaslurm/runs" \
    >"$S/again.log" 2>&1 && grep -q 'no run to make' "$S/again.log" && [ "$(squeue -h | wc -l)" = 0 ] &&
    pass resubmit_nothing_missing || fail resubmit_nothing_missing "$(tail -3 "$S/again.log")"
diff <(grep -v '^#' data/reference/quick/fig3/sweep.tsv) <(grep -v '^#' "$S/viaslurm/data/fig3/sweep.tsv") \
    >/dev/null && pass same_as_reference || fail same_as_reference
[ $nfail -eq 0 ]
