# Command-line tests: run the real `pathcast` binary (env PATHCAST_EXE) and
# check exit status, stdout and stderr.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(APPEND sources ${CMAKE_CURRENT_SOURCE_DIR}/run_pathcast.cpp)
pathcast_add_test(cli_tests SOURCES ${sources} LIBS pathcast_io)
add_dependencies(cli_tests pathcast)
