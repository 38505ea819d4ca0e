#!/usr/bin/env bash
# The encode step after a pathcast render array (README "Render farms"):
# one task that runs once every frame exists, submitted by
# farm/slurm/submit.sh with --dependency=afterok:<array job id>.
#
#   sbatch --dependency=afterok:1234 farm/slurm/encode.sbatch batch /shared/jobs.yaml --encode-only
#   sbatch --dependency=afterok:1234 farm/slurm/encode.sbatch render SCENE PATH -o PATTERN --video FILE
#
# With `render`, every frame is complete and skipped, so the run only encodes
# the video (docs/outputs.md#resume: resume is the default). Re-running it is harmless, hence
# --requeue.
#SBATCH --job-name=pathcast-encode
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=slurm-%j.out
set -euo pipefail

if [ $# -eq 0 ]; then
  echo "encode.sbatch: give a pathcast command line, e.g. 'batch jobs.yaml --encode-only'" >&2
  exit 64
fi

# This step must see every frame, never one shard: drop array variables in
# case it was submitted as (or from) an array task.
unset SLURM_ARRAY_TASK_ID SLURM_ARRAY_TASK_MIN SLURM_ARRAY_TASK_MAX \
  SLURM_ARRAY_TASK_COUNT SLURM_ARRAY_TASK_STEP JOB_COMPLETION_INDEX PATHCAST_SHARDS

pathcast=${PATHCAST:-pathcast}
echo "encode.sbatch: job ${SLURM_JOB_ID:-?} on $(hostname): $pathcast $*" >&2
exec "$pathcast" "$@"
