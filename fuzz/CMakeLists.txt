# Fuzz targets: libFuzzer with clang (the `sanitize` preset), or, with
# any other compiler, the same targets linked to replay_main.cpp, which runs
# every seed and regression input once (for a g++ build with
# -DPATHCAST_BUILD_FUZZERS=ON).
#
#   cmake --preset sanitize && cmake --build --preset sanitize
#   build-sanitize/fuzz/fuzz_path_loader -dict=fuzz/dict/camera_path.dict \
#       -max_total_time=60 build-sanitize/corpus/path_loader paths tests/data/paths
#
# The first corpus directory is where libFuzzer writes new inputs; the source
# directories after it are only read.
set(path_seeds
  ${PROJECT_SOURCE_DIR}/paths
  ${PROJECT_SOURCE_DIR}/tests/data/paths/good
  ${PROJECT_SOURCE_DIR}/tests/data/paths/bad)
set(scene_seeds
  ${PROJECT_SOURCE_DIR}/scenes
  ${PROJECT_SOURCE_DIR}/tests/data/scenes/bad)
set(jobs_seeds
  ${PROJECT_SOURCE_DIR}/jobs
  ${PROJECT_SOURCE_DIR}/tests/data/jobs)
# Files users download: the test data, and fuzz/seeds/NAME — assets the
# tests build in code (tests/interop/gltf_builder.h, the nerfstudio and mesh
# fixtures) and `pathcast export` of paths/, saved as files.
set(mesh_seeds ${PROJECT_SOURCE_DIR}/tests/data/scenes/bad/meshes)

if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(use_libfuzzer ON)
else()
  set(use_libfuzzer OFF)
endif()

# pathcast_fuzzer(NAME SEEDS dir... [LIBS lib...]): fuzz/NAME.cpp against the
# io module (and LIBS); a ctest test runs it over its seeds and its regression
# inputs fuzz/corpus/NAME.
function(pathcast_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SEEDS;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pathcast_io ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(use_libfuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    # -runs=0: execute the given corpus once, generate nothing.
    set(mode -runs=0)
  else()
    target_sources(${name} PRIVATE replay_main.cpp)
    set(mode)
  endif()
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${regressions})
    list(APPEND ARG_SEEDS ${regressions})
  endif()
  add_test(NAME ${name}_seeds COMMAND ${name} ${mode} ${ARG_SEEDS})
  # The leaks of libraries we do not build, with why (as the sanitize preset).
  # Textures are decoded by the image module, which is not next to the
  # fuzzers (docs/architecture.md#the-image-module).
  add_dependencies(${name} pathcast_oiio)
  set_tests_properties(${name}_seeds PROPERTIES LABELS fuzz ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/sanitizers/lsan.supp:print_suppressions=0;PATHCAST_IMAGE_MODULE=$<TARGET_FILE:pathcast_oiio>")
endfunction()

pathcast_fuzzer(fuzz_path_loader SEEDS ${path_seeds})
pathcast_fuzzer(fuzz_yaml SEEDS ${path_seeds} ${scene_seeds})
# Renders what it accepts: needs the render module (Embree).
pathcast_fuzzer(fuzz_scene_loader SEEDS ${scene_seeds} LIBS pathcast_render)
pathcast_fuzzer(fuzz_jobs SEEDS ${jobs_seeds})
# Outside data: camera imports (interop) and mesh files (scene, assimp).
pathcast_fuzzer(fuzz_gltf_import SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/fuzz_gltf_import LIBS pathcast_interop)
pathcast_fuzzer(fuzz_nerfstudio_import SEEDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/fuzz_nerfstudio_import
  LIBS pathcast_interop)
pathcast_fuzzer(fuzz_ply_check SEEDS ${mesh_seeds} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/fuzz_ply_check
  LIBS pathcast_scene)
pathcast_fuzzer(fuzz_obj_mtl SEEDS ${mesh_seeds} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/fuzz_obj_mtl
  LIBS pathcast_scene OpenImageIO::OpenImageIO)  # OIIO writes its texture fixtures
