#!/usr/bin/env bash
# ctest farm.slurm (label `farm`; SPEC §9): renders through a real Slurm.
#
# Starts a single-node Slurm cluster on this machine (slurm_cluster.sh),
# submits a render with the repo's kit (farm/slurm/submit.sh: an array of 4
# tasks, then the encode step depending on it), waits for both with a bounded
# timeout, and checks that
#   - every task succeeded and rendered its own shard: the shards' sizes add
#     up to the frame count (a task rendering everything would not);
#   - the run resumed what an "interrupted" earlier run had left in the
#     output directory: its complete frame skipped, its temporary removed;
#   - the encode step started only after every task had ended;
#   - the frame files are byte-identical to a local single-process run, with
#     no stray temporaries;
#   - the video exists and holds every frame;
#   - a requeued task (as after preemption) resumes: renders nothing, changes
#     nothing.
# Every daemon it started is stopped, by PID, whatever happens (trap EXIT).
#
# Exit 77 (ctest SKIP_RETURN_CODE) when Slurm or munge are not installed or
# we are not root (slurmd must be, to start jobs) — unless
# PATHCAST_REQUIRE_FARM=1, as in CI, which turns the skip into a failure.
# PATHCAST_KEEP_FARM=1 keeps the cluster's directory for inspection.
set -euo pipefail
export PATH=$PATH:/usr/sbin:/sbin

source_dir=${PATHCAST_SOURCE_DIR:?PATHCAST_SOURCE_DIR must name the source tree}
exe=${PATHCAST_EXE:?PATHCAST_EXE must name the pathcast binary}
started=$SECONDS

not_here() {
  if [ "${PATHCAST_REQUIRE_FARM:-0}" = 1 ]; then
    echo "FAIL: $* (PATHCAST_REQUIRE_FARM=1: the farm test may not be skipped)" >&2
    exit 1
  fi
  echo "SKIP: $* (the farm test needs Debian's slurm-wlm and munge: bash scripts/setup.sh)" >&2
  exit 77
}
missing=()
for tool in munged munge unmunge slurmctld slurmd sbatch squeue scontrol scancel sinfo ffprobe; do
  command -v "$tool" >/dev/null || missing+=("$tool")
done
[ ${#missing[@]} -eq 0 ] || not_here "missing ${missing[*]}"
[ "$(id -u)" -eq 0 ] || not_here "not root"

fail() {
  echo "FAIL: $*" >&2
  exit 1
}

cluster_dir=$(mktemp -d "${TMPDIR:-/tmp}/pathcast-farm.XXXXXX")
# shellcheck source-path=SCRIPTDIR source=slurm_cluster.sh
source "$source_dir/tests/farm/slurm_cluster.sh"

on_exit() {
  local rc=$?
  set +e
  if [ "$rc" -ne 0 ]; then
    local f
    for f in "$cluster_dir"/log/*.out "$cluster_dir"/log/*.log "$cluster_dir"/farm/logs/*; do
      [ -s "$f" ] || continue
      echo "---- $f (last 30 lines)" >&2
      tail -n 30 "$f" >&2
    done
  fi
  cluster_stop
  if [ "${PATHCAST_KEEP_FARM:-0}" = 1 ]; then
    echo "farm: kept $cluster_dir" >&2
  else
    rm -rf "$cluster_dir"
  fi
  echo "farm: $((SECONDS - started)) s in all" >&2
  exit "$rc"
}
trap on_exit EXIT
trap 'exit 143' TERM
trap 'exit 130' INT
trap 'exit 129' HUP

cluster_start

# The job: tiny frames, EXR with AOVs plus PNG, 10 frames.
scene=$source_dir/scenes/primitives.yaml
path=$source_dir/tests/farm/data/short_orbit.yaml
options=(--width 48 --height 27 --spp 2 --png)
frame_count=10

# The reference: one local process, every frame.
"$exe" render "$scene" "$path" -o "$cluster_dir/ref/frame_####.exr" "${options[@]}" --threads 1 --quiet

# The farm run, through the kit, into a directory an interrupted earlier run
# left behind (SPEC §7): frame 3 complete (both its files: a frame is complete
# only when every output of it exists), frame 5 a half-written temporary. The
# farm must keep the first and remove the second.
cd "$cluster_dir"
mkdir -p farm/out
cp ref/frame_0003.exr ref/frame_0003.png farm/out/
head -c 100 ref/frame_0005.exr >farm/out/.frame_0005.exr.tmp-99999-0
seeded=1
read -r array_id encode_id < <(PATHCAST=$exe PATHCAST_LOG_DIR=$cluster_dir/farm/logs \
  bash "$source_dir/farm/slurm/submit.sh" --tasks 4 render "$scene" "$path" \
  -o "$cluster_dir/farm/out/frame_####.exr" "${options[@]}" --video "$cluster_dir/farm/video.mp4")
[ -n "${encode_id:-}" ] || fail "submit.sh did not print two job ids"

# Wait until neither job is pending or running (or 300 s pass).
wait_until 300 queue_empty "$array_id" "$encode_id" ||
  fail "jobs $array_id/$encode_id still queued after 300 s: $(squeue -j "$array_id,$encode_id")"

# Field NAME of a one-line `scontrol -o show job` record.
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p" <<<"$2"; }
succeeded() { [ "$(field JobState "$1")" = COMPLETED ] && [ "$(field ExitCode "$1")" = 0:0 ]; }

mapfile -t tasks < <(scontrol -o show job "$array_id")
[ ${#tasks[@]} -eq 4 ] || fail "expected 4 array tasks, scontrol shows ${#tasks[@]}"
encode=$(scontrol -o show job "$encode_id")
latest_end=""
for t in "${tasks[@]}"; do
  id=$(field ArrayTaskId "$t")
  succeeded "$t" || fail "task $id: $(field JobState "$t"), exit $(field ExitCode "$t")"
  end=$(field EndTime "$t")
  [[ $end > $latest_end ]] && latest_end=$end
done
succeeded "$encode" || fail "encode job: $(field JobState "$encode"), exit $(field ExitCode "$encode")"
# ISO times compare as strings; equal seconds are allowed.
encode_start=$(field StartTime "$encode")
[[ $encode_start < $latest_end ]] && fail "encode started at $encode_start, before the last task ended ($latest_end)"

# Each task rendered its shard: its last progress line "frame k/n" gives the
# number n of frames it rendered (SPEC §8). Shards of 10 frames in 4 are 3,
# 3, 2, 2 (frame 3 is in shard 3's, which skipped it), so each task rendered
# 1 to 3 frames and together every frame but the one already complete — a
# task rendering everything, or a frame rendered twice, shows here.
total=0
for ((i = 0; i < 4; i++)); do
  log=$cluster_dir/farm/logs/render_${array_id}_$i.out
  n=$(sed -n 's|^frame [0-9]*/\([0-9]*\) .*|\1|p' "$log" | tail -n 1)
  [ -n "$n" ] || fail "task $i rendered no frame (log $log)"
  ((n >= 1 && n <= 3)) || fail "task $i rendered $n frames, expected 1 to 3 of $frame_count"
  total=$((total + n))
done
[ "$total" -eq $((frame_count - seeded)) ] ||
  fail "the tasks rendered $total frames in all, expected $((frame_count - seeded))"
grep -q "1 of 2 frames already complete" "$cluster_dir/farm/logs/render_${array_id}_3.out" ||
  fail "task 3 did not report frame 3 as complete"

# Bit for bit the local run, and nothing else in the directory (the stale
# temporary is gone: `ls -A` would show it).
expected=$(cd ref && ls -A)
[ "$(wc -l <<<"$expected")" -eq $((2 * frame_count)) ] || fail "the reference run wrote: $expected"
[ "$(cd farm/out && ls -A)" = "$expected" ] || fail "farm files differ from the reference's: $(cd farm/out && ls -A)"
for f in $expected; do
  cmp "ref/$f" "farm/out/$f" || fail "farm/out/$f differs from the local run's"
done

frames=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
  -of csv=p=0 farm/video.mp4) || fail "no readable video"
[ "$frames" = "$frame_count" ] || fail "the video holds $frames frames, expected $frame_count"

# Requeue, as preemption with --requeue does: task 1 runs again with the same
# shard, finds its frames complete and renders nothing; the files stay as
# they were. (A requeued job waits out a BeginTime of ~2 minutes; releasing
# it with StartTime=now is what an admin would do.)
scontrol requeue "${array_id}_1"
scontrol update JobId="${array_id}_1" StartTime=now
wait_until 120 queue_empty "$array_id" || fail "requeued task 1 did not finish within 120 s"
task=$(scontrol -o show job "${array_id}_1")
if ! succeeded "$task" || [ "$(field Restarts "$task")" != 1 ]; then
  fail "requeued task 1: $(field JobState "$task"), exit $(field ExitCode "$task"), restarts $(field Restarts "$task")"
fi
log=$cluster_dir/farm/logs/render_${array_id}_1.out
grep -q "(restart 1)" "$log" || fail "task 1 shows no restart in its log $log (--open-mode=append)"
grep -q "3 of 3 frames already complete" "$log" || fail "requeued task 1 did not resume (log $log)"
[ "$(cd farm/out && ls -A)" = "$expected" ] || fail "after the requeue: $(cd farm/out && ls -A)"
for f in $expected; do
  cmp "ref/$f" "farm/out/$f" || fail "farm/out/$f changed after the requeue"
done

echo "farm: OK: $frame_count frames on 4 Slurm array tasks equal the local run; video of $frames frames;" \
  "encode after the array; a requeued task resumed (jobs $array_id, $encode_id)" >&2
