#!/bin/sh
# recipes/slurm.sh - make GOALS on a SLURM cluster: the runs as a job array,
# one task per run, then GOALS themselves (summaries, TSVs, figures) as a
# job that starts when the array has ended.
#
#   make GOALS RUNNER=slurm [VAR=value ...]        (recipes/slurm.mk calls:)
#   sh recipes/slurm.sh GOAL... -- VAR=value...
#
# 1. `make -k GOALS VARS RUNNER=list`: every run that is out of date (the
#    sweep template's, recipes/sweep.mk, and any made through
#    vm_run_recording_failure, recipes/runs.mk) appends its path to a list
#    and fails with status 99 instead of running, so that nothing depending
#    on it is made; everything else GOALS need and that needs no such run
#    (the programs, the relaxed initial tissues, rows of existing runs) is
#    made here, on the submitting machine.
# 2. sbatch --array=1-N: task i makes the run on line i of the list
#    (`make VARS RUN`, so the run's .args, checkpoint and failure handling
#    are those of a local make; a task killed by its time limit leaves a
#    checkpoint that the next make resumes).
# 3. sbatch --dependency=afterany:ARRAY: `make VARS GOALS`.  A run whose
#    task did not finish is made by this job itself; submit again (the same
#    command) to spread such runs over the cluster instead.
# With no run to make, step 3 is run here, without SLURM.
#
# Nothing assumes a shared /tmp or a login shell: the list, the job scripts
# (#!/bin/sh, cd to the project, MAKEFLAGS cleared) and the logs are in
# RUN_DIR/slurm/<time>-<pid>/, inside the tree the nodes share with the
# submitting machine (they must see the project directory anyway).
#
# Environment: SBATCH_OPTS   extra sbatch options for every job (partition,
#                            account, --time=..., ...), word-split;
#              VM_SLURM_WAIT=1  wait for the last job (scontrol) and fail
#                            unless it completed with status 0.
# Exit: 0 submitted (or done), 1 failure (the log named on stderr).
set -u
goals=
while [ $# -gt 0 ] && [ "$1" != -- ]; do goals="$goals $1"; shift; done
[ $# -gt 0 ] && shift
vars=$*                    # VAR=value words (no spaces inside a value)
[ -n "$goals" ] || { echo "slurm.sh: no goal (make GOALS RUNNER=slurm)" >&2; exit 1; }
wait_for_it=${VM_SLURM_WAIT:-0}
# make exports its command-line variables: none of them (RUNNER=slurm above
# all) may reach the makes below except as given on their command lines
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES RUNNER VM_RUN_LIST
for v in $vars; do unset "${v%%=*}"; done
root=$(pwd)
mk=$(command -v "${MAKE:-make}") || { echo "slurm.sh: no make" >&2; exit 1; }
for p in sbatch; do
    command -v $p >/dev/null || { echo "slurm.sh: $p not found (is this a SLURM submit host?)" >&2; exit 1; }
done
run_dir=$("$mk" --no-print-directory -s $vars RUNNER=local print-run-dir) || exit 1
case $run_dir in /*) ;; *) run_dir=$root/$run_dir ;; esac
d=$run_dir/slurm/$(date -u +%Y%m%dT%H%M%S)-$$
mkdir -p "$d" || exit 1
list=$d/runs.txt
: > "$list"

# 1. the runs
"$mk" --no-print-directory -k $goals $vars RUNNER=list VM_RUN_LIST="$list" >"$d/list.log" 2>&1
bad=$(grep 'Error [0-9]' "$d/list.log" | grep -v 'Error 99$')
if [ -n "$bad" ]; then
    echo "slurm.sh: making what the runs need failed (log: $d/list.log):" >&2
    tail -20 "$d/list.log" >&2
    exit 1
fi
n=$(grep -c . "$list")
qvars=$(for v in $vars; do printf "'%s' " "$v"; done)

# the final make (here or as a job)
cat >"$d/final.sh" <<EOF
#!/bin/sh
# made by recipes/slurm.sh: the goals once the runs are made
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES RUNNER VM_RUN_LIST
cd '$root' || exit 1
exec '$mk' --no-print-directory $qvars RUNNER=local $goals
EOF
if [ "$n" -eq 0 ]; then
    echo "slurm.sh: no run to make; making$goals here"
    sh "$d/final.sh"
    exit $?
fi

# 2. the array
cat >"$d/task.sh" <<EOF
#!/bin/sh
# made by recipes/slurm.sh: array task i makes the run on line i of runs.txt
unset MAKEFLAGS MFLAGS MAKELEVEL MAKEOVERRIDES RUNNER VM_RUN_LIST
cd '$root' || exit 1
run=\$(sed -n "\${SLURM_ARRAY_TASK_ID}p" '$list')
[ -n "\$run" ] || { echo "no run \$SLURM_ARRAY_TASK_ID in $list" >&2; exit 1; }
exec '$mk' --no-print-directory $qvars RUNNER=local "\$run"
EOF
array=$(sbatch --parsable ${SBATCH_OPTS:-} --job-name=vm-runs --array=1-"$n" --ntasks=1 \
        --cpus-per-task=1 --chdir="$root" --output="$d/task-%a.log" "$d/task.sh") || {
    echo "slurm.sh: sbatch of the array failed" >&2; exit 1; }
array=${array%%;*}
echo "slurm.sh: $n runs: job array $array (logs $d/task-*.log)"

# 3. the goals after it
final=$(sbatch --parsable ${SBATCH_OPTS:-} --job-name=vm-goals --dependency=afterany:"$array" \
        --ntasks=1 --chdir="$root" --output="$d/final.log" "$d/final.sh") || {
    echo "slurm.sh: sbatch of the final job failed" >&2; exit 1; }
final=${final%%;*}
echo "slurm.sh:$goals: job $final after the array (log $d/final.log)"
[ "$wait_for_it" = 1 ] || exit 0
# wait for it (scontrol, every second: sbatch --wait polls far more slowly)
lost=0
while :; do
    info=$(scontrol -o show job "$final" 2>/dev/null) || {
        lost=$((lost + 1))
        [ $lost -lt 60 ] || { echo "slurm.sh: no answer about job $final for a minute" >&2; exit 1; }
        sleep 1; continue; }
    lost=0
    state=$(printf '%s\n' "$info" | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
    case $state in
        PENDING|RUNNING|CONFIGURING|COMPLETING|SUSPENDED|"") sleep 1 ;;
        *) break ;;
    esac
done
rc=$(printf '%s\n' "$info" | sed -n 's/.* ExitCode=\([0-9]*\):.*/\1/p')
echo "slurm.sh:$goals: job $final $state, exit status ${rc:-?}"
[ "$state" = COMPLETED ] && [ "${rc:-1}" = 0 ]
