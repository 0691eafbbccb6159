# SPDX-License-Identifier: BSD-3-Clause
# The one version of perch: the top-level project(VERSION). Everything that
# shows or stamps a version reads it from here:
#
#   perch::version        INTERFACE target with <perch/version.hpp>
#                         (perch::kVersion, "MAJOR.MINOR.PATCH")
#   perch_add_version_options()
#                         called once at the end of the top-level
#                         CMakeLists.txt: every perch-* executable answers
#                         --version (cmake/version/version_option.cpp), so
#                         no program's main() needs to know about it
#   CPack (packaging/)    package versions
set(PERCH_VERSION ${PROJECT_VERSION})
set(PERCH_VERSION_HEADER_DIR ${CMAKE_BINARY_DIR}/generated/version)
configure_file(${CMAKE_CURRENT_LIST_DIR}/version/version.hpp.in
               ${PERCH_VERSION_HEADER_DIR}/perch/version.hpp @ONLY)
add_library(perch_version INTERFACE)
add_library(perch::version ALIAS perch_version)
target_include_directories(perch_version INTERFACE
  $<BUILD_INTERFACE:${PERCH_VERSION_HEADER_DIR}>)

# Every executable target named perch-* in the given directory and below.
function(perch_collect_programs dir out)
  set(found "")
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE" AND t MATCHES "^perch-")
      list(APPEND found ${t})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    perch_collect_programs(${sub} sub_found)
    list(APPEND found ${sub_found})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

function(perch_add_version_options)
  perch_collect_programs(${PROJECT_SOURCE_DIR} programs)
  foreach(t ${programs})
    # The header's folder is given to this one source only, so the
    # programs' own sources keep their command lines (and ccache entries).
    set(hook ${PERCH_SOURCE_DIR}/cmake/version/version_option.cpp)
    target_sources(${t} PRIVATE ${hook})
    set_property(SOURCE ${hook} TARGET_DIRECTORY ${t} APPEND PROPERTY
                 INCLUDE_DIRECTORIES ${PERCH_VERSION_HEADER_DIR})
  endforeach()
  set(PERCH_PROGRAMS ${programs} PARENT_SCOPE)
endfunction()
