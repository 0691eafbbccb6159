# SPDX-License-Identifier: BSD-3-Clause
# Warnings are errors on gcc. Third-party headers come in as SYSTEM includes
# through their imported targets, so only perch's own code is held to this.
set(PERCH_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
    -Wcast-align -Wunused -Woverloaded-virtual -Wnull-dereference
    -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND PERCH_WARNINGS -Werror -Wmisleading-indentation -Wduplicated-cond
       -Wlogical-op)
endif()

# perch_target_warnings(<target>): apply the project's warning set.
function(perch_target_warnings target)
  target_compile_options(${target} PRIVATE
    $<$<COMPILE_LANGUAGE:CXX>:${PERCH_WARNINGS}>)
endfunction()
