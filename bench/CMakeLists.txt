# pathcast_bench: a program, not a test (docs/architecture.md#tests) — see BENCHMARKS.md.
# Built by default (PATHCAST_BUILD_BENCH=ON); needs nothing beyond the
# product's own dependencies.
add_executable(pathcast_bench
  bench_main.cpp bench_common.cpp bench_rays.cpp bench_engine.cpp bench_output.cpp bench_process.cpp bench_export.cpp bench_quality.cpp bench_primary.cpp
  raw_loop.cpp raw_scene.cpp alloc_count.cpp
  ${PROJECT_SOURCE_DIR}/tests/output/exr_oiio_reference.cpp)  # the OIIO EXR writer it compares with
target_link_libraries(pathcast_bench PRIVATE pathcast_app OpenImageIO::OpenImageIO)
# The raw loop gets the renderer's optimisation flags, so the comparison is
# compiler-for-compiler fair (renderer/render/CMakeLists.txt).
set_source_files_properties(raw_loop.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno;-fno-trapping-math")
target_compile_definitions(pathcast_bench PRIVATE PATHCAST_EXE="$<TARGET_FILE:pathcast>")
add_dependencies(pathcast_bench pathcast)
