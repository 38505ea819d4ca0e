# End-to-end tests of the `pathcast` binary (run through PATHCAST_EXE): exit
# status, stdout and stderr. Every .cpp here is part of it (tests and helpers
# such as run_pathcast.cpp) — except render_*.cpp, below.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER sources EXCLUDE REGEX "/render_[^/]*\\.cpp$")
pathcast_add_test(cli_tests LABEL cli SOURCES ${sources} LIBS pathcast_io pathcast_plot OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json
  SLOW SampleErrors.EveryBadFileHasItsPlaceAndMessage SceneErrors.EveryBadSceneHasItsStatusPlaceAndMessage
       BatchErrors.EveryBadJobsFileHasItsPlaceMessageAndStatus SampleUsage.BadFlagsAreUsageErrors
       SampleExamples.EveryExampleSamplesCleanly BatchSignals.* BatchShards.SlurmArrayVariables
       GenerateCli.EveryKindOnTheAtriumPassesCheck GenerateCli.BadInputIsOneLineTheRightStatusAndNoFile)
add_dependencies(cli_tests pathcast)

# The render, info and demo commands: their tests read images back with
# OIIO, whose start-up (~0.6 s per process) the tests above need not pay.
file(GLOB render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render_*.cpp)
pathcast_add_test(render_cli_tests LABEL cli SOURCES ${render_sources} ${CMAKE_CURRENT_SOURCE_DIR}/run_pathcast.cpp
  LIBS pathcast_app OpenImageIO::OpenImageIO
  SLOW RenderOutput.EveryExampleSceneWithEveryExamplePath RenderErrors.CommandLineMistakesAreUsageErrorsBeforeAnyOutput
       RenderDemo.* RenderReference.*)
add_dependencies(render_cli_tests pathcast)

# `cmake --install` into a temporary prefix, then the installed binary, man
# page and bash completion (install_test.sh).
add_test(NAME cli.install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(cli.install PROPERTIES LABELS cli TIMEOUT 120)
