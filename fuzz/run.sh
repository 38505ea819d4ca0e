#!/usr/bin/env bash
# Runs every fuzz target of build-sanitize/ (the `sanitize` preset) and fails
# on any finding: a crash, a sanitizer report, an escaping foreign exception,
# a broken invariant (fuzz/fuzz_check.h), a leak, an input slower than 10 s or
# one using more than 2 GiB. Two ways:
#
#   fuzz/run.sh ci                           what CI runs: reproducible
#   fuzz/run.sh SECONDS_EACH [TARGET...]     exploring by hand (default 60)
#
# `ci` gives each target a fixed number of inputs (the table below, 30-60 s
# each on a 2-core machine) from seed 1, starting from the seeds alone (a
# fresh corpus in build-sanitize/corpus-ci/) and never re-reading the corpus
# while it runs: the same amount of fuzzing on a fast or a loaded machine, and
# the same start, which a time bound does not give. It is not bit-exact from
# run to run (libFuzzer's scheduling varies a little), so fuzz for longer by
# hand before a change to a loader lands.
#
# By hand, the random seed is PATHCAST_FUZZ_SEED (default 1; 0 for a random
# one) and new inputs go to build-sanitize/corpus/NAME, kept between runs
# (later runs start where earlier ones stopped); the seeds are only read.
#
# A finding is saved as build-sanitize/artifacts/NAME-crash-… (or -oom-,
# -timeout-, -leak-): reproduce it with `build-sanitize/fuzz/NAME FILE`, and
# fix it with a regression file (tests/data/{paths,scenes,jobs}/bad/ for bad
# input, fuzz/corpus/NAME/ for an accepted one and for the file formats of
# the importers).
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-60}
build=${PATHCAST_FUZZ_BUILD:-build-sanitize}
# Textures are decoded by the image module, which is not next to the fuzzers.
export PATHCAST_IMAGE_MODULE=${PATHCAST_IMAGE_MODULE:-$PWD/$build/pathcast_oiio.so}
path_seeds="paths tests/data/paths/good tests/data/paths/bad"
scene_seeds="scenes tests/data/scenes/bad"
jobs_seeds="jobs tests/data/jobs"
mesh_seeds="tests/data/scenes/bad/meshes"
targets=(fuzz_path_loader fuzz_yaml fuzz_scene_loader fuzz_jobs
  fuzz_gltf_import fuzz_nerfstudio_import fuzz_ply_check fuzz_obj_mtl)
if [ $# -gt 1 ]; then targets=("${@:2}"); fi
# Inputs per target in `ci` mode, sized by the rates measured on this machine
# size (2 cores, ASan + UBSan; fuzz_obj_mtl decodes textures, 4-10 inputs a
# second): 8 targets, about 7 minutes in all.
declare -A ci_runs=([fuzz_path_loader]=120000 [fuzz_yaml]=36000 [fuzz_scene_loader]=280000
  [fuzz_jobs]=400000 [fuzz_gltf_import]=90000 [fuzz_nerfstudio_import]=200000
  [fuzz_ply_check]=15000 [fuzz_obj_mtl]=300)
declare -A dict=([fuzz_path_loader]=fuzz/dict/camera_path.dict [fuzz_yaml]=fuzz/dict/yaml.dict
  [fuzz_scene_loader]=fuzz/dict/scene.dict [fuzz_jobs]=fuzz/dict/jobs.dict
  [fuzz_gltf_import]=fuzz/dict/gltf.dict [fuzz_nerfstudio_import]=fuzz/dict/nerfstudio.dict
  [fuzz_ply_check]=fuzz/dict/ply.dict [fuzz_obj_mtl]=fuzz/dict/obj_mtl.dict)
declare -A seeds=([fuzz_path_loader]="$path_seeds" [fuzz_yaml]="$path_seeds $scene_seeds"
  [fuzz_scene_loader]="$scene_seeds" [fuzz_jobs]="$jobs_seeds"
  [fuzz_gltf_import]="fuzz/seeds/fuzz_gltf_import" [fuzz_nerfstudio_import]="fuzz/seeds/fuzz_nerfstudio_import"
  [fuzz_ply_check]="$mesh_seeds fuzz/seeds/fuzz_ply_check" [fuzz_obj_mtl]="$mesh_seeds fuzz/seeds/fuzz_obj_mtl")

# Leaks of libraries we do not build, each with why (tests/sanitizers/lsan.supp).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0}"
mkdir -p "$build/artifacts" "$build/logs"
failed=()
for name in "${targets[@]}"; do
  exe="$build/fuzz/$name"
  [ -x "$exe" ] || { echo "fuzz/run.sh: $exe not built (cmake --preset sanitize && cmake --build --preset sanitize)"; exit 2; }
  if [ "$mode" = ci ]; then
    corpus="$build/corpus-ci/$name"
    rm -rf "$corpus"
    limit=(-runs="${ci_runs[$name]}" -seed=1 -reload=0 -max_total_time=600)
    what="${ci_runs[$name]} inputs"
    budget=600
  else
    corpus="$build/corpus/$name"
    limit=(-max_total_time="$mode" -seed="${PATHCAST_FUZZ_SEED:-1}")
    what="${mode}s"
    budget=$mode
  fi
  mkdir -p "$corpus"
  read -r -a extra <<<"${seeds[$name]}"
  [ -d "fuzz/corpus/$name" ] && extra+=("fuzz/corpus/$name")
  log="$build/logs/$name.log"
  echo "fuzz/run.sh: $name, $what (log: $log)"
  status=0
  # The outer timeout only guards against a fuzzer that cannot stop (a
  # sanitizer stuck reporting on a huge heap); libFuzzer stops itself.
  timeout -s KILL $((budget + 300)) "$exe" "${limit[@]}" -timeout=10 -rss_limit_mb=2048 \
    -malloc_limit_mb=512 -dict="${dict[$name]}" -artifact_prefix="$build/artifacts/$name-" \
    -print_final_stats=1 "$corpus" "${extra[@]}" >"$log" 2>&1 || status=$?
  grep -E '^#[0-9]+.*(DONE|INITED)' "$log" | tail -1 || true
  grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "$log" | tr '\n' ' '
  echo
  if [ "$status" -ne 0 ]; then
    echo "fuzz/run.sh: $name FAILED (status $status); the end of its log:"
    grep -v '^#[0-9]' "$log" | tail -60
    failed+=("$name")
  fi
done

if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz/run.sh: findings in ${failed[*]}; inputs in $build/artifacts/"
  exit 1
fi
echo "fuzz/run.sh: no findings"
