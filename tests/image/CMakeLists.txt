# image: the PNG encoder, the Raster type and reading through the image
# module, checked against OpenImageIO linked here directly.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pathcast_add_test(image_tests LABEL unit SOURCES ${sources} LIBS pathcast_image OpenImageIO::OpenImageIO Imath::Imath)
