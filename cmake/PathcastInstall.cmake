# Installation (`cmake --install build --prefix P`, README "Install"):
#   P/bin/pathcast
#   P/lib/pathcast/pathcast_oiio.so                    (the image module, loaded on demand:
#                                                       docs/architecture.md#the-image-module)
#   P/share/man/man1/pathcast.1                        (help2man, from the real --help)
#   P/share/bash-completion/completions/pathcast       (scripts/gen-completion.sh, from the real --help)
#   P/share/pathcast/{scenes,paths,jobs}               (the example files)
#   P/share/doc/pathcast/                              (README, docs/)
# The man page and the completion are generated from the built binary, so
# they describe exactly the options it takes.
include(GNUInstallDirs)

find_program(HELP2MAN help2man)
set(_man ${PROJECT_BINARY_DIR}/pathcast.1)
set(_completion ${PROJECT_BINARY_DIR}/pathcast.bash)
if(HELP2MAN)
  add_custom_command(OUTPUT ${_man}
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section=1
      "--name=offline camera-path renderer (Squad/Bezier keyframes, Embree ray casting)"
      --help-option=--help-all --version-option=--version
      --include=${PROJECT_SOURCE_DIR}/docs/pathcast.h2m
      --output=${_man} $<TARGET_FILE:pathcast>
    DEPENDS pathcast ${PROJECT_SOURCE_DIR}/docs/pathcast.h2m
    COMMENT "Generating the man page pathcast.1 from pathcast --help-all"
    VERBATIM)
else()
  message(STATUS "help2man not found: no man page (scripts/setup.sh installs it)")
endif()
add_custom_command(OUTPUT ${_completion}
  COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/gen-completion.sh $<TARGET_FILE:pathcast> ${_completion}
  DEPENDS pathcast ${PROJECT_SOURCE_DIR}/scripts/gen-completion.sh
  COMMENT "Generating the bash completion from pathcast --help"
  VERBATIM)
add_custom_target(pathcast_install_files ALL DEPENDS ${_completion} $<$<BOOL:${HELP2MAN}>:${_man}>)

install(TARGETS pathcast RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Always lib/pathcast (not the multiarch libdir): the binary finds it as
# ../lib/pathcast/ from its own folder (renderer/image/image_module.h).
install(TARGETS pathcast_oiio LIBRARY DESTINATION lib/pathcast)
if(HELP2MAN)
  install(FILES ${_man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES ${_completion} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME pathcast)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/paths ${PROJECT_SOURCE_DIR}/jobs
  DESTINATION ${CMAKE_INSTALL_DATADIR}/pathcast)
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
