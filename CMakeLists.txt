cmake_minimum_required(VERSION 3.25)
project(pathcast VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(PATHCAST_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PATHCAST_BUILD_BENCH "Build the benchmark programs" ON)
# fuzz/: libFuzzer targets with clang (the `fuzz` preset), replay drivers
# over the seed corpus with other compilers (the `asan` preset).
option(PATHCAST_BUILD_FUZZERS "Build the fuzz targets" OFF)

# Determinism: no fast-math, no fused multiply-add contraction (results must
# not depend on what the compiler chose to fuse).
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(PathcastModule)

find_package(glm REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenImageIO REQUIRED)  # in the image module alone (renderer/image_oiio), and the tests
find_package(Imath REQUIRED)  # half floats of the textures (renderer/scene/texture_image.cpp)
find_package(OpenEXR 3 REQUIRED)  # EXR frames are written with it directly (renderer/output/exr_writer.h)
find_package(PkgConfig REQUIRED)
pkg_check_modules(libdeflate REQUIRED IMPORTED_TARGET libdeflate)  # EXR ZIP blocks (renderer/output/exr_zip.h)
find_package(assimp REQUIRED)
find_package(Freetype REQUIRED)  # raster text of the plots (renderer/plot/text_raster.h)
find_package(Threads REQUIRED)

# Debian's OpenImageIO config lists /usr/include/opencv4, which does not exist
# without OpenCV installed; drop it so consumers configure cleanly.
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
if(_oiio_inc)
  list(FILTER _oiio_inc EXCLUDE REGEX "opencv4")
  set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")
endif()

# Modules, bottom floor first: nothing below imports upward.
#   base  -> image, path, scene -> render -> check -> io -> app
# (image_oiio is the dlopen-ed image module, linked by nothing)
add_subdirectory(renderer/base)
add_subdirectory(renderer/image)
add_subdirectory(renderer/path)
add_subdirectory(renderer/scene)
add_subdirectory(renderer/render)
add_subdirectory(renderer/check)
add_subdirectory(renderer/generate)
add_subdirectory(renderer/io)
add_subdirectory(renderer/interop)
add_subdirectory(renderer/output)
add_subdirectory(renderer/plot)
add_subdirectory(renderer/app)
add_subdirectory(renderer/image_oiio)
include(PathcastInstall)

if(PATHCAST_BUILD_TESTS OR PATHCAST_BUILD_FUZZERS)
  enable_testing()
endif()

if(PATHCAST_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()

if(PATHCAST_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# bench/: pathcast_bench, its own small harness (BENCHMARKS.md).
if(PATHCAST_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
