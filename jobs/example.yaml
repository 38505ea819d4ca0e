# example.yaml — a jobs file for `pathcast batch` (README "Batch rendering"):
# three flythroughs of two scenes, small and quick, each into its own folder.
#
# What it shows:
#   - `batch: 1`, then `defaults:` (render options by their long names:
#     width, height, spp, integrator, orientation, position, frames, png, exr)
#     and `jobs:`, each with a unique `name`, a `scene`, a `path` and an
#     `output` pattern, optionally a `video` and its own options;
#   - file names are relative to this file (so out/ is the repository's out/);
#   - the two primitives jobs share one scene: it is loaded and its Embree
#     scene built once for both (see "scenes_built" in the summary).
#
# Try:  pathcast batch jobs/example.yaml                 # everything, then the videos
#       pathcast batch jobs/example.yaml --frames 0-9    # a quick look: frames 0-9 of each job
#       pathcast batch jobs/example.yaml --shard 0/2     # half of all frames (run 1/2 elsewhere),
#       pathcast batch jobs/example.yaml --encode-only   #   then the videos once both are done
# Rerun after an interruption: complete frames are skipped. The summary is
# written beside this file as example.summary.json.
batch: 1
defaults: {width: 320, height: 180, spp: 1}
jobs:
  - name: orbit
    scene: ../scenes/primitives.yaml
    path: ../paths/orbit.yaml
    output: ../out/batch/orbit/frame_####.png
    video: ../out/batch/orbit.mp4
  - name: orbit-normals          # the same scene and path, another integrator
    scene: ../scenes/primitives.yaml
    path: ../paths/orbit.yaml
    output: ../out/batch/orbit-normals/frame_####.exr
    integrator: normals
    orientation: slerp
    frames: 0-240:4             # every 4th frame (no video: it would need every frame)
  - name: atrium
    scene: ../scenes/atrium.yaml
    path: ../paths/atrium.yaml
    output: ../out/batch/atrium/frame_####.png
    video: ../out/batch/atrium.mp4
    spp: 2
