#!/usr/bin/env bash
# One task of a pathcast render array on Slurm (README "Render farms").
#
#   sbatch --array=0-7 farm/slurm/render_array.sbatch batch /shared/jobs.yaml
#   sbatch --array=0-7 farm/slurm/render_array.sbatch render SCENE PATH -o PATTERN
#
# The arguments are a pathcast command line without `--shard`: pathcast reads
# SLURM_ARRAY_TASK_ID/_MIN/_COUNT itself and renders every N-th frame of the
# selection, so the array's tasks are disjoint and their union is the whole
# job (docs/cli.md#shards). farm/slurm/submit.sh submits this and the dependent encode.
#
# Preemption and requeue: frames are written atomically (docs/outputs.md#atomic-writes) and resume
# is the default, so a task that is killed and requeued (same
# SLURM_ARRAY_TASK_ID, hence the same shard) skips the frames it finished
# and removes stale temporaries. Hence --requeue, and --open-mode=append so
# a requeued task adds to its log instead of truncating it.
#SBATCH --job-name=pathcast-render
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=slurm-%A_%a.out
set -euo pipefail

if [ $# -eq 0 ]; then
  echo "render_array.sbatch: give a pathcast command line, e.g. 'batch jobs.yaml'" >&2
  exit 64
fi
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "render_array.sbatch: not an array task (submit with sbatch --array=0-N)" >&2
  exit 64
fi

pathcast=${PATHCAST:-pathcast}

# Use the CPUs Slurm gave this task, not every core of the node (the node may
# be shared with other tasks; without task/affinity nothing else enforces it).
# SLURM_CPUS_PER_TASK is set only with --cpus-per-task; SLURM_CPUS_ON_NODE is
# what the allocation holds on this node otherwise.
args=("$@")
threads_given=0
for a in "${args[@]}"; do
  case $a in --threads | --threads=*) threads_given=1 ;; esac
done
if [ "$threads_given" -eq 0 ]; then
  args+=(--threads "${SLURM_CPUS_PER_TASK:-${SLURM_CPUS_ON_NODE:-1}}")
fi

echo "render_array.sbatch: task ${SLURM_ARRAY_TASK_ID} of array ${SLURM_ARRAY_JOB_ID:-?}" \
  "(restart ${SLURM_RESTART_COUNT:-0}) on $(hostname): $pathcast ${args[*]}" >&2
# exec: pathcast itself receives Slurm's SIGTERM on preemption or scancel
# and removes its temporaries before exiting.
exec "$pathcast" "${args[@]}"
