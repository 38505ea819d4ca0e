#!/usr/bin/env bash
# pathcast side by side with what a user would pick instead (BENCHMARKS.md):
# the same mesh (the atrium exported by pathcast_bench --export-ply), the same
# camera poses (`pathcast sample`), the same resolution, one sun with shadows,
# a 30-frame flythrough; wall time per frame of each tool, including its scene
# parse and BVH build, and the ratio to pathcast's.
#   bench/setup-compare.sh            # povray, blender (once)
#   bench/compare_tools.sh [BUILD_DIR]
# Environment: TRIANGLES (300000), WIDTH (1280), HEIGHT (720), FRAMES (30),
# TOOLS ("pathcast povray blender"), WORK (scratch dir; default a new temp dir).
# Not part of ctest.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(dirname "$here")
build=$(cd "${1:-$root/build}" && pwd)
TRIANGLES=${TRIANGLES:-300000} WIDTH=${WIDTH:-1280} HEIGHT=${HEIGHT:-720} FRAMES=${FRAMES:-30}
TOOLS=${TOOLS:-"pathcast povray blender"}
work=${WORK:-$(mktemp -d /tmp/pathcast-compare.XXXXXX)}
mkdir -p "$work"
pathcast="$build/pathcast"
now() { date +%s.%N; }
per_frame() { awk -v a="$1" -v b="$2" -v n="$FRAMES" 'BEGIN { printf "%.4f", (b - a) / n }'; }

# The scene: scenes/atrium.yaml at TRIANGLES. `scene_sun`: one sample a pixel,
# one sun with shadows, no sky-occlusion rays and no denoiser, like the other
# tools' set-up; `scene_default`: the scene's own settings (the shipped
# defaults: several samples, sky rays, denoised).
settings='s/^render: {.*}/render: {width: 1280, height: 720, spp: 1, integrator: shaded, ao_samples: 0, denoise: false}/'
sed -e "s/triangles: 300000/triangles: $TRIANGLES/" -e "$settings" \
  "$root/scenes/atrium.yaml" >"$work/scene_sun.yaml"
grep -q 'spp: 1, integrator: shaded, ao_samples: 0, denoise: false' "$work/scene_sun.yaml" ||
  { echo "compare_tools.sh: scenes/atrium.yaml has no one-line render: {...} to replace" >&2; exit 1; }
sed -e "s/triangles: 300000/triangles: $TRIANGLES/" "$root/scenes/atrium.yaml" >"$work/scene_default.yaml"
# The flythrough resampled so that FRAMES frames span its 6 s.
fps=$(awk -v n="$FRAMES" 'BEGIN { printf "%.10g", n / 6 }')
sed -e "s/^fps: 24/fps: $fps/" "$root/paths/atrium.yaml" >"$work/path.yaml"
"$pathcast" sample "$work/path.yaml" --format csv | head -n $((FRAMES + 1)) >"$work/poses.csv"
sun=$(sed -n 's/^sun: {direction: \[\([^]]*\)\].*/\1/p' "$root/scenes/atrium.yaml" | tr -d ' ' | tr ',' ' ')
"$build/bench/pathcast_bench" --export-ply "$work/atrium.ply" --e2e-size "$TRIANGLES"

declare -A seconds
run_pathcast() {  # name scene
  rm -rf "$work/$1"
  local a b
  a=$(now)
  "$pathcast" render "$2" "$work/path.yaml" -o "$work/$1/f_####.png" --frames 0-$((FRAMES - 1)) \
    --width "$WIDTH" --height "$HEIGHT" --force --quiet
  b=$(now)
  seconds[$1]=$(per_frame "$a" "$b")
}

for tool in $TOOLS; do
  case $tool in
    pathcast)
      run_pathcast pathcast "$work/scene_sun.yaml"
      run_pathcast pathcast_default "$work/scene_default.yaml"
      ;;
    povray)
      mkdir -p "$work/pov"
      # shellcheck disable=SC2086
      python3 "$here/pov_scene.py" "$work/atrium.ply" "$work/poses.csv" "$work/pov" "$WIDTH" "$HEIGHT" $sun
      a=$(now)
      (cd "$work/pov" && povray +Iscene.pov +Opov_.png +FN +W"$WIDTH" +H"$HEIGHT" -D -A +KFI0 \
        +KFF$((FRAMES - 1)) +KI0 +KF$((FRAMES - 1)) >"$work/pov/log.txt" 2>&1)
      b=$(now)
      seconds[povray]=$(per_frame "$a" "$b")
      ;;
    blender)
      mkdir -p "$work/blender"
      a=$(now)
      # shellcheck disable=SC2086
      blender -b --factory-startup -P "$here/blender_render.py" -- "$work/atrium.ply" "$work/poses.csv" \
        "$work/blender" "$WIDTH" "$HEIGHT" $sun >"$work/blender/log.txt" 2>&1
      b=$(now)
      seconds[blender]=$(per_frame "$a" "$b")
      seconds[blender_render]=$(sed -n 's/^BLENDER_FRAME_SECONDS //p' "$work/blender/log.txt" |
        tr ' ' '\n' | sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
      ;;
    *) echo "unknown tool $tool" >&2; exit 64 ;;
  esac
done

echo "atrium $TRIANGLES triangles, ${WIDTH}x${HEIGHT}, $FRAMES frames, load $(cut -d' ' -f1-3 /proc/loadavg); files in $work"
printf '%-44s %10s %10s\n' "tool (wall time, scene build included)" "s/frame" "x pathcast"
base=${seconds[pathcast]:-}
for key in pathcast pathcast_default povray blender blender_render; do
  [ -n "${seconds[$key]:-}" ] || continue
  case $key in
    pathcast) label="pathcast shaded, spp 1, sun + shadow, ao 0" ;;
    pathcast_default) label="pathcast, the scene's defaults (denoised)" ;;
    povray) label="POV-Ray mesh2, parallel light, no AA" ;;
    blender) label="Blender Cycles, 1 spp, 0 bounces" ;;
    blender_render) label="  (median render call only, BVH kept)" ;;
  esac
  ratio=$([ -n "$base" ] && awk -v t="${seconds[$key]}" -v b="$base" 'BEGIN { printf "%.1f", t / b }' || echo -)
  printf '%-44s %10s %10s\n' "$label" "${seconds[$key]}" "$ratio"
done
