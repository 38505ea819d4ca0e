file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pathcast_add_test(plots_tests LABEL unit SOURCES ${sources} LIBS pathcast_plot OpenImageIO::OpenImageIO)
