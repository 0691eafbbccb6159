# SPDX-License-Identifier: BSD-3-Clause
# Each component's tests live in their own sub-folder (unit/<c>, hil/<c>,
# bench/<c>, fuzz/<c>), listed here explicitly; configuring fails if a test
# folder with a CMakeLists.txt is not listed.
#
# PERCH_UNIT_TEST_FOLDERS (a list, empty by default) keeps only those unit/
# folders: the arm64 preset's subset, which runs under qemu-user.
set(PERCH_UNIT_TEST_FOLDERS "" CACHE STRING "Only these tests/unit folders (empty: every test)")
if(PERCH_BUILD_TESTS AND PERCH_UNIT_TEST_FOLDERS)
  foreach(child IN LISTS PERCH_UNIT_TEST_FOLDERS)
    add_subdirectory(unit/${child})
  endforeach()
elseif(PERCH_BUILD_TESTS)
  perch_add_components(unit mavlink firmware geometry companion render sim fc scenarios realtime
                       mission service structure modal packaging)
  perch_add_components(hil sim realtime mission)
  perch_add_components(fuzz mavlink loaders formats)
endif()
if(PERCH_BUILD_BENCH)
  perch_add_components(bench mavlink firmware companion sim modal)
endif()
