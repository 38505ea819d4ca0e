# output: frame encoding (EXR/PNG), atomic writes, patterns, write queue,
# video, frame selection and progress.
#
# Two executables: loading OpenImageIO and its ~250 shared libraries costs
# ~0.7 s per process, and ctest starts one process per test. The tests that
# need no image library link with --as-needed so they start instantly.
# (Their code avoids fmt: OIIO's headers give io objects weak copies of fmt
# functions, and resolving one from libpathcast_output.a drags OIIO back in.)
set(logic_tests frame_selection_test.cpp progress_test.cpp output_pattern_test.cpp)
list(TRANSFORM logic_tests PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM sources ${logic_tests})
# exr_oiio_reference.cpp: the OIIO writer the EXR tests compare against.
pathcast_add_test(output_tests LABEL unit SOURCES ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/exr_oiio_reference.cpp
  LIBS pathcast_app OpenImageIO::OpenImageIO
  SLOW VideoCodecs.EveryCodecEncodesAndFfprobeNamesIt VideoCodecs.CrfChangesTheVideo)
pathcast_add_test(output_logic_tests LABEL unit SOURCES ${logic_tests} LIBS pathcast_app)
target_link_options(output_logic_tests PRIVATE -Wl,--as-needed)
