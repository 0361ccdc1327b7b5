# Layering enforced by the build. Every library includes headers as "folder/file.h" from the
# source root, but no target gets the source root as an include path: each library exposes only
# its own folders (or files), through an include root of its own in the build tree that holds
# symbolic links to exactly those paths. A target therefore finds the headers of the libraries
# it links (target_link_libraries passes their roots on) and nothing else, so an include across
# the layers that CMakeLists.txt does not allow fails to compile ("No such file or directory").
# tests/layering checks that it does.

# fragcheck_expose(TARGET PATH...): PATHs (relative to the source root; folders or files, globs
# allowed) become visible as "PATH" to TARGET and to everything that links it.
function(fragcheck_expose target)
  set(root "${CMAKE_BINARY_DIR}/include/${target}")
  foreach(pattern IN LISTS ARGN)
    file(GLOB matches CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE "${CMAKE_SOURCE_DIR}"
         "${CMAKE_SOURCE_DIR}/${pattern}")
    if(NOT matches)
      message(FATAL_ERROR "fragcheck_expose(${target}): nothing matches ${pattern}")
    endif()
    foreach(path IN LISTS matches)
      get_filename_component(parent "${root}/${path}" DIRECTORY)
      file(MAKE_DIRECTORY "${parent}")
      if(NOT IS_SYMLINK "${root}/${path}")
        file(CREATE_LINK "${CMAKE_SOURCE_DIR}/${path}" "${root}/${path}" SYMBOLIC)
      endif()
    endforeach()
  endforeach()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "EXECUTABLE")
    target_include_directories(${target} PRIVATE "${root}")
  else()
    target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${root}>")
  endif()
endfunction()
