# End-to-end tests of the `pathcast` binary (run through PATHCAST_EXE): exit
# status, stdout and stderr. Every .cpp here is part of it (tests and helpers
# such as run_pathcast.cpp).
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pathcast_add_test(cli_tests SOURCES ${sources} LIBS pathcast_io nlohmann_json::nlohmann_json)
add_dependencies(cli_tests pathcast)
