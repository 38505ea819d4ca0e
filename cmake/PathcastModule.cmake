# pathcast_module(NAME DEPS ...): a static library from every .cpp in the
# calling folder. Modules are folders; adding a file to a folder adds it to
# its module, so parallel work never fights over source lists.
function(pathcast_module name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  list(FILTER sources EXCLUDE REGEX "/main\\.cpp$")
  if(sources)
    add_library(${name} STATIC ${sources})
    set(scope PUBLIC)
  else()  # a module that so far has headers only
    add_library(${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(${name} ${scope} ${PROJECT_SOURCE_DIR}/renderer ${PROJECT_BINARY_DIR}/renderer)
  target_link_libraries(${name} ${scope} ${ARG_DEPS})
endfunction()
