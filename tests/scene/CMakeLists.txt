file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pathcast_add_test(scene_tests LABEL unit SOURCES ${sources} LIBS pathcast_scene OpenImageIO::OpenImageIO)
