# One test executable per module; each folder owns its CMakeLists.txt.
#
# pathcast_add_test(NAME LABEL unit|cli SOURCES... LIBS... [CLI filter...]
#                   [SLOW filter...])
# builds a GoogleTest binary and registers each of its tests with ctest under
# exactly one label (README "Set-up", docs/architecture.md#tests):
#   unit  in-process tests of one module
#   cli   tests that run the real pathcast binary
#   browser  the report page in a headless browser (tests/browser)
#   slow  the few tests that take seconds each (whole renders, batch runs,
#         video encodes); CI runs them once, in the plain build
# LABEL is the executable's own label; CLI and SLOW are gtest filter patterns
# (`Suite.*`, `Suite.Name`) that move matching tests to `cli` or `slow`.
function(pathcast_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;LIBS;CLI;SLOW" ${ARGN})
  if(NOT ARG_LABEL MATCHES "^(unit|cli|browser)$")
    message(FATAL_ERROR "pathcast_add_test(${name}): LABEL must be unit, cli or browser")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    PATHCAST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PATHCAST_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # Each group is discovered with a gtest filter of its own (positive
  # patterns, then `-` and the negative ones), so the groups are disjoint.
  list(JOIN ARG_SLOW ":" slow)
  list(JOIN ARG_CLI ":" cli)
  set(moved ${ARG_SLOW} ${ARG_CLI})
  list(JOIN moved ":" moved)
  set(groups "${ARG_LABEL}=*-${moved}")
  if(cli)
    list(APPEND groups "cli=${cli}-${slow}")
  endif()
  if(slow)
    list(APPEND groups "slow=${slow}")
  endif()
  # In-process tests find the image module by PATHCAST_IMAGE_MODULE (their
  # binaries are not next to it); the binary run by cli tests finds it as
  # users' does (docs/architecture.md#the-image-module).
  # (A second variable goes in ENVIRONMENT_MODIFICATION: a list in
  # ENVIRONMENT would be split into properties by gtest_discover_tests.)
  set(module_env)
  if(ARG_LABEL STREQUAL "unit")
    set(module_env ENVIRONMENT_MODIFICATION "PATHCAST_IMAGE_MODULE=set:$<TARGET_FILE:pathcast_oiio>")
  endif()
  add_dependencies(${name} pathcast_oiio)
  foreach(group IN LISTS groups)
    string(REGEX REPLACE "=.*" "" label "${group}")
    string(REGEX REPLACE "^[a-z]+=" "" filter "${group}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${filter}"
      PROPERTIES LABELS ${label} ENVIRONMENT "PATHCAST_EXE=$<TARGET_FILE:pathcast>" ${module_env})
  endforeach()
endfunction()

foreach(dir base image path scene render check generate io interop output plots cli farm browser)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
