# output: frame encoding (EXR/PNG), atomic writes, patterns, write queue,
# video, frame selection and progress.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pathcast_add_test(output_tests SOURCES ${sources} LIBS pathcast_app pathcast_io)
