# image_oiio: the image module pathcast_oiio.so (docs/architecture.md#the-image-module),
# the one library that links OpenImageIO. Loaded with dlopen by renderer/image
# on first use, so commands that read no image never load OIIO's ~240 shared
# objects. It shares nothing with pathcast but image/module_abi.h.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pathcast_oiio MODULE ${sources})
target_include_directories(pathcast_oiio PRIVATE ${PROJECT_SOURCE_DIR}/renderer)
target_link_libraries(pathcast_oiio PRIVATE OpenImageIO::OpenImageIO)
# Next to the executable in the build tree, where the loader looks first.
set_target_properties(pathcast_oiio PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Export the entry point alone: OIIO's inline fmt and the module's own
# symbols stay inside it.
target_link_options(pathcast_oiio PRIVATE -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
set_target_properties(pathcast_oiio PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
