# render: Embree scene built once, pinhole camera, integrators, film, tiled frame loop.
pathcast_module(pathcast_render DEPS pathcast_base pathcast_path pathcast_scene embree TBB::tbb)
# The frame loop is the product's hot path: -O3 lets GCC vectorise its
# 16-lane loops, -fno-math-errno lets it use sqrt instructions there and
# -fno-trapping-math lets it turn per-lane selects into blends. None of them
# changes a value (no fast-math: no reassociation, reciprocals or finite-only
# assumptions; FP contraction stays off), so images stay bit-identical to an
# unoptimised build.
target_compile_options(pathcast_render PRIVATE
  $<$<CONFIG:Release,RelWithDebInfo>:-O3 -fno-math-errno -fno-trapping-math>)
