# SPDX-License-Identifier: BSD-3-Clause
# perch_add_components(<folder> <child>...)
#
# Adds <folder>/<child> for each listed child, in the order given (the order
# of dependencies), and fails the configure step when a listed child has no
# CMakeLists.txt or when <folder> holds a sub-folder with a CMakeLists.txt
# that is not listed. A component therefore never vanishes silently and the
# build never depends on the alphabetical order of folder names.
function(perch_add_components folder)
  if(folder STREQUAL ".")
    set(base ${CMAKE_CURRENT_SOURCE_DIR})
    set(prefix "")
  else()
    set(base ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
    set(prefix "${folder}/")
  endif()
  foreach(child IN LISTS ARGN)
    if(NOT EXISTS ${base}/${child}/CMakeLists.txt)
      message(FATAL_ERROR
        "${CMAKE_CURRENT_LIST_FILE}: component '${prefix}${child}' is listed but "
        "${base}/${child}/CMakeLists.txt does not exist")
    endif()
  endforeach()
  file(GLOB present RELATIVE ${base} ${base}/*/CMakeLists.txt)
  foreach(entry IN LISTS present)
    get_filename_component(child ${entry} DIRECTORY)
    if(NOT child IN_LIST ARGN)
      message(FATAL_ERROR
        "${CMAKE_CURRENT_LIST_FILE}: folder '${prefix}${child}' has a CMakeLists.txt "
        "but is not listed in perch_add_components(${folder} ...); add it in "
        "dependency order")
    endif()
  endforeach()
  foreach(child IN LISTS ARGN)
    add_subdirectory(${base}/${child} ${CMAKE_CURRENT_BINARY_DIR}/${prefix}${child})
  endforeach()
endfunction()
