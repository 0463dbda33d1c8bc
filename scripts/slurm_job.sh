#!/bin/bash
# slurm_job.sh: one step of a distributed glassgen render on Slurm, copied
# into the job folder by scripts/render_tiles.sh or scripts/animate.sh
# (--engine slurm) next to slurm_job.env (its settings: DRIVER, BUILD,
# JOBDIR, RETRIES) and submit.sh. submit.sh passes the job folder to sbatch
# (--chdir, --output) and --cpus-per-task (--threads), and chains the steps:
#   slurm_job.sh pretrace               radiosity samples (+RFO), with radiosity only
#   --array=0-N-1 slurm_job.sh task     after the pretrace succeeded: task k runs
#                                       job.sh on line k+1 of todo.txt (a tile or frame)
#   slurm_job.sh finish                 after the array ended in any state: stitch the
#                                       tiles / assemble the frames, naming any missing
# The job folder, the repository's scripts and the build folder must be on a
# path every node sees (Slurm's usual shared home or project file system).
# A task that fails is requeued (scontrol requeue) until it has run RETRIES
# times (SLURM_RESTART_COUNT counts the requeues). job.sh skips finished
# results, so running submit.sh again renders only what is missing.
# Exit codes (README): 0 ok, 2 bad use or job folder, 4 the step failed.
#SBATCH --ntasks=1
#SBATCH --requeue
#SBATCH --open-mode=append
set -euo pipefail
# Slurm runs a copy of this script from its spool: the job folder is the
# working directory (sbatch --chdir).
[ -f slurm_job.env ] || { echo "glassgen: $(pwd)/slurm_job.env: not a job folder" >&2; exit 2; }
source ./slurm_job.env
case "${1:-}" in
  pretrace|finish)
    exec "$DRIVER" --build "$BUILD" --jobdir "$JOBDIR" --stage "$1" ;;
  task)
    task=${SLURM_ARRAY_TASK_ID:?slurm_job.sh task: runs as an array task (sbatch --array)}
    name=$(sed -n "$((task + 1))p" todo.txt)
    [ -n "$name" ] || { echo "glassgen: slurm_job.sh: task $task: no line $((task + 1)) in todo.txt" >&2; exit 2; }
    rc=0
    ./job.sh "$name" || rc=$?
    [ "$rc" = 0 ] && exit 0
    runs=$(( ${SLURM_RESTART_COUNT:-0} + 1 ))
    if [ "$runs" -lt "$RETRIES" ] && command -v scontrol >/dev/null; then
      echo "slurm_job.sh: $name failed (exit $rc, run $runs of $RETRIES): requeued" >&2
      scontrol requeue "${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID}"
    fi
    exit "$rc" ;;
  *) echo "glassgen: slurm_job.sh: usage: slurm_job.sh pretrace|task|finish" >&2; exit 2 ;;
esac
