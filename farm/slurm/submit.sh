#!/usr/bin/env bash
# Submits a pathcast render to Slurm as an array job plus a dependent encode
# step (README "Render farms").
#
#   farm/slurm/submit.sh JOBS.yaml [TASKS]
#       array of TASKS (default 4) tasks each running `pathcast batch JOBS.yaml`
#       on its shard, then `pathcast batch JOBS.yaml --encode-only` once all
#       of them succeeded.
#   farm/slurm/submit.sh [--tasks N] render SCENE PATH -o PATTERN [--video FILE] [options]
#       the same for one `pathcast render`: the array renders without
#       --video, the encode step reruns the full command line, which skips
#       every (complete) frame and encodes the video.
#
# Prints "ARRAY_ID ENCODE_ID" (just ARRAY_ID when there is nothing to encode)
# on stdout, for scripts; a human summary on stderr.
#
# Environment:
#   PATHCAST              the pathcast binary (default: `pathcast` on PATH);
#                         resolved to an absolute path now, so it must be the
#                         same path on the compute nodes (a shared install)
#   PATHCAST_LOG_DIR      directory of the task logs (default ./slurm-logs)
#   PATHCAST_SBATCH_ARGS  extra sbatch options for both jobs, split on spaces,
#                         e.g. "--partition=render --time=04:00:00 --cpus-per-task=4"
#   SBATCH_*              sbatch's own input variables work as usual
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
usage() {
  sed -n '2,16s/^# \{0,1\}//p' "$0" >&2
  exit 64
}

tasks=4
if [ "${1:-}" = "--tasks" ]; then
  [ $# -ge 2 ] || usage
  tasks=$2
  shift 2
fi
[ $# -ge 1 ] || usage

if [ "$1" = "render" ]; then
  render_args=()
  encode_args=("$@")
  video=""
  shift
  while [ $# -gt 0 ]; do
    case $1 in
      --video)
        [ $# -ge 2 ] || usage
        video=$2
        shift 2
        ;;
      --video=*)
        video=${1#--video=}
        shift
        ;;
      *)
        render_args+=("$1")
        shift
        ;;
    esac
  done
  render_args=(render "${render_args[@]}")
  [ -n "$video" ] || encode_args=()
else
  case $# in
    1) ;;
    2) tasks=$2 ;;
    *) usage ;;
  esac
  [ -f "$1" ] || {
    echo "submit.sh: no jobs file '$1'" >&2
    exit 66
  }
  jobs_file=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
  render_args=(batch "$jobs_file")
  encode_args=(batch "$jobs_file" --encode-only)
fi

case $tasks in
  '' | *[!0-9]* | 0)
    echo "submit.sh: TASKS must be a positive integer, found '$tasks'" >&2
    exit 64
    ;;
esac

PATHCAST=$(command -v "${PATHCAST:-pathcast}") || {
  echo "submit.sh: no pathcast binary '${PATHCAST:-pathcast}' (set PATHCAST)" >&2
  exit 66
}
export PATHCAST
log_dir=${PATHCAST_LOG_DIR:-slurm-logs}
mkdir -p "$log_dir"
log_dir=$(cd "$log_dir" && pwd)
# shellcheck disable=SC2206 # word splitting of the user's options is the point
extra=(${PATHCAST_SBATCH_ARGS:-})

# --parsable prints "ID" or "ID;CLUSTER".
array_id=$(sbatch --parsable "${extra[@]}" --array="0-$((tasks - 1))" \
  --output="$log_dir/render_%A_%a.out" "$here/render_array.sbatch" "${render_args[@]}")
array_id=${array_id%%;*}
echo "submit.sh: render array $array_id, $tasks tasks: ${render_args[*]}" >&2

if [ ${#encode_args[@]} -eq 0 ]; then
  echo "$array_id"
  exit 0
fi
# afterok on an array job waits for every task; if one fails the dependency
# can never be met and --kill-on-invalid-dep cancels the encode instead of
# leaving it pending for ever.
encode_id=$(sbatch --parsable "${extra[@]}" --dependency="afterok:$array_id" \
  --kill-on-invalid-dep=yes --output="$log_dir/encode_%j.out" \
  "$here/encode.sbatch" "${encode_args[@]}")
encode_id=${encode_id%%;*}
echo "submit.sh: encode $encode_id after $array_id: ${encode_args[*]}" >&2
echo "$array_id $encode_id"
