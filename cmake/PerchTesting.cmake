# SPDX-License-Identifier: BSD-3-Clause
# Test helpers shared by every component.
#
#   perch_add_gtest(<name> SOURCES <files...> LIBS <targets...> [LABELS <l...>])
#     builds a GoogleTest program and registers each test case with CTest
#     (discovered when the tests run, not at build time; under an emulator
#     the program is one CTest test).
#
#   perch_add_emulator_wrappers()
#     in a cross build with CMAKE_CROSSCOMPILING_EMULATOR (arm64 under
#     qemu-user): writes <build>/bin-emulated/<program>, one shell script per
#     executable target that runs it under the emulator, and points the
#     tests' PERCH_BIN_DIR there, so that a test that starts a program
#     (fork/exec, popen) starts it under qemu too. Call it once, after every
#     target is defined.
include(GoogleTest)
find_package(GTest REQUIRED)

if(CMAKE_CROSSCOMPILING_EMULATOR)
  set(PERCH_TEST_BIN_DIR ${CMAKE_BINARY_DIR}/bin-emulated)
else()
  set(PERCH_TEST_BIN_DIR ${CMAKE_BINARY_DIR}/bin)
endif()

function(perch_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  perch_target_warnings(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main
                        GTest::gmock)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${CMAKE_BINARY_DIR}/tests)
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    # Under qemu-user each process start costs seconds (the emulated dynamic
    # loader relocates OpenCV's ~250 libraries), so each program is one CTest
    # test running all its cases; GoogleTest prints the per-case counts.
    add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PERCH_SOURCE_DIR})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}"
      ENVIRONMENT "PERCH_SOURCE_DIR=${PERCH_SOURCE_DIR};PERCH_BIN_DIR=${PERCH_TEST_BIN_DIR}")
    return()
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    WORKING_DIRECTORY ${PERCH_SOURCE_DIR}
    # One variable per property: GoogleTest's discovery script splits a
    # list-valued ENVIRONMENT, so the second variable goes through
    # ENVIRONMENT_MODIFICATION.
    PROPERTIES LABELS "${ARG_LABELS}"
               ENVIRONMENT "PERCH_SOURCE_DIR=${PERCH_SOURCE_DIR}"
               ENVIRONMENT_MODIFICATION "PERCH_BIN_DIR=set:${PERCH_TEST_BIN_DIR}")
endfunction()

function(_perch_executable_targets dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  set(found "")
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE")
      list(APPEND found ${t})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _perch_executable_targets(${sub} more)
    list(APPEND found ${more})
  endforeach()
  set(${out} ${found} PARENT_SCOPE)
endfunction()

function(perch_add_emulator_wrappers)
  if(NOT CMAKE_CROSSCOMPILING_EMULATOR)
    return()
  endif()
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR "\" \"" emulator)
  _perch_executable_targets(${PROJECT_SOURCE_DIR} programs)
  foreach(p IN LISTS programs)
    file(GENERATE OUTPUT ${PERCH_TEST_BIN_DIR}/${p}
         CONTENT "#!/bin/sh\nexec \"${emulator}\" \"$<TARGET_FILE:${p}>\" \"$@\"\n"
         FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                          WORLD_READ WORLD_EXECUTE)
  endforeach()
endfunction()
