# SPDX-License-Identifier: BSD-3-Clause
# Bare-metal Cortex-M test images and their ctest tests (cross builds only).
#   perch-fw-replay-image: replays tools/fixtures/flight_3s.jsonl (compiled in
#     as replay_fixture.inc) and prints the estimates over semihosting;
#   perch-fw-size-probe: the library alone, for the size report.
if(PERCH_ARM_CPU STREQUAL "cortex-m7")
  set(PERCH_QEMU_MACHINE mps2-an500)
  set(PERCH_QEMU_CPU cortex-m7)
else()
  set(PERCH_QEMU_MACHINE mps2-an386)
  set(PERCH_QEMU_CPU cortex-m4)
endif()
find_program(PERCH_QEMU qemu-system-arm REQUIRED)
find_program(PERCH_ARM_NM arm-none-eabi-nm REQUIRED)
find_program(PERCH_ARM_SIZE arm-none-eabi-size REQUIRED)
find_program(PERCH_PYTHON python3 REQUIRED)

add_library(perch_fw_port_rt OBJECT startup.c semihost.c)

function(perch_fw_image name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:perch_fw_port_rt>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${CMAKE_CURRENT_SOURCE_DIR}/../tools)
  target_link_libraries(${name} PRIVATE perch::firmware)
  target_link_options(${name} PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld -nostartfiles
                      -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  set_target_properties(${name} PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mps2.ld)
  perch_target_warnings(${name})
endfunction()

perch_fw_image(perch-fw-replay-image replay_main.cpp ../tools/replay_core.cpp)
set_source_files_properties(replay_main.cpp PROPERTIES OBJECT_DEPENDS
                            ${CMAKE_CURRENT_SOURCE_DIR}/replay_fixture.inc)
perch_fw_image(perch-fw-size-probe size_probe.cpp)

add_test(NAME firmware_qemu_replay_${PERCH_ARM_CPU}
  COMMAND ${CMAKE_COMMAND} -DQEMU=${PERCH_QEMU} -DMACHINE=${PERCH_QEMU_MACHINE}
          -DCPU=${PERCH_QEMU_CPU} -DIMAGE=$<TARGET_FILE:perch-fw-replay-image>
          -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/qemu_replay.jsonl
          -DEXPECTED=${PERCH_SOURCE_DIR}/firmware/tools/fixtures/flight_3s.expected.jsonl
          -DPYTHON=${PERCH_PYTHON} -DCOMPARE=${CMAKE_CURRENT_SOURCE_DIR}/compare_jsonl.py
          -P ${CMAKE_CURRENT_SOURCE_DIR}/run_qemu_compare.cmake)
set_tests_properties(firmware_qemu_replay_${PERCH_ARM_CPU} PROPERTIES TIMEOUT 180 LABELS arm)

foreach(image perch-fw-replay-image perch-fw-size-probe)
  add_test(NAME firmware_no_heap_no_exceptions_${image}_${PERCH_ARM_CPU}
    COMMAND ${CMAKE_COMMAND} -DNM=${PERCH_ARM_NM} -DIMAGE=$<TARGET_FILE:${image}>
            -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
  set_tests_properties(firmware_no_heap_no_exceptions_${image}_${PERCH_ARM_CPU}
                       PROPERTIES LABELS arm)
endforeach()

add_test(NAME firmware_size_report_${PERCH_ARM_CPU}
  COMMAND ${CMAKE_COMMAND} -DSIZE=${PERCH_ARM_SIZE} -DCPU=${PERCH_ARM_CPU}
          -DPROBE=$<TARGET_FILE:perch-fw-size-probe> -DLIBRARY=$<TARGET_FILE:perch_firmware>
          -DREPORT=${CMAKE_BINARY_DIR}/firmware_size_${PERCH_ARM_CPU}.txt
          -P ${CMAKE_CURRENT_SOURCE_DIR}/size_report.cmake)
set_tests_properties(firmware_size_report_${PERCH_ARM_CPU} PROPERTIES LABELS arm)

# The check itself must be able to fail: an image that uses the heap.
perch_fw_image(perch-fw-heap-canary heap_canary.cpp)
target_link_options(perch-fw-heap-canary PRIVATE --specs=nosys.specs)
add_test(NAME firmware_symbol_check_catches_heap_${PERCH_ARM_CPU}
  COMMAND ${CMAKE_COMMAND} -DNM=${PERCH_ARM_NM} -DIMAGE=$<TARGET_FILE:perch-fw-heap-canary>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_symbols.cmake)
set_tests_properties(firmware_symbol_check_catches_heap_${PERCH_ARM_CPU}
                     PROPERTIES PASS_REGULAR_EXPRESSION " T malloc" LABELS arm)
