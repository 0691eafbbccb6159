# SPDX-License-Identifier: BSD-3-Clause
# Fails when the linked image contains heap or exception machinery.
cmake_policy(SET CMP0007 NEW)
execute_process(COMMAND ${NM} -C ${IMAGE} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${IMAGE}")
endif()
set(forbidden "malloc" "free" "calloc" "realloc" "_sbrk" "operator new" "operator delete"
    "__cxa_allocate_exception" "__cxa_throw" "__cxa_begin_catch" "__cxa_end_catch"
    "__gxx_personality_v0" "_Unwind_Resume" "_Unwind_RaiseException" "__cxa_pure_virtual"
    "typeinfo for")
string(REPLACE "\n" ";" lines "${syms}")
set(found "")
foreach(line IN LISTS lines)
  # "<address> <type> <name>": match the whole name, or its start for the C++ ones.
  string(REGEX REPLACE "^[0-9a-fA-F]* *[A-Za-z] " "" name "${line}")
  string(REGEX REPLACE "@.*$" "" name "${name}")
  foreach(f IN LISTS forbidden)
    if(name STREQUAL f OR name STREQUAL "_${f}_r" OR name MATCHES "^${f}[ (]" OR
       (f MATCHES "^(__|_U|typeinfo)" AND name MATCHES "^${f}"))
      list(APPEND found "${line}")
    endif()
  endforeach()
endforeach()
list(LENGTH lines n)
if(found)
  string(REPLACE ";" "\n  " found "${found}")
  message(FATAL_ERROR "${IMAGE} links forbidden symbols:\n  ${found}")
endif()
message(STATUS "${IMAGE}: ${n} symbols, none of: ${forbidden}")
