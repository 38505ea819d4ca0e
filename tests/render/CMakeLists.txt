file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pathcast_add_test(render_tests LABEL unit SOURCES ${sources} LIBS pathcast_render OpenImageIO::OpenImageIO)  # OIIO writes the texture fixtures
