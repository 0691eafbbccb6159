# SPDX-License-Identifier: BSD-3-Clause
# Size report of the library on this target: the size probe image (library +
# startup + the libm/libgcc routines it calls) and the archive itself.
# Targets: flash (text + data) <= 24 KiB, RAM (data + bss) <= 8 KiB.
execute_process(COMMAND ${SIZE} ${PROBE} OUTPUT_VARIABLE probe_out RESULT_VARIABLE rc1)
execute_process(COMMAND ${SIZE} -t ${LIBRARY} OUTPUT_VARIABLE lib_out RESULT_VARIABLE rc2)
if(NOT rc1 EQUAL 0 OR NOT rc2 EQUAL 0)
  message(FATAL_ERROR "arm-none-eabi-size failed")
endif()
string(REGEX MATCH "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)" _ "${probe_out}")
set(text ${CMAKE_MATCH_1})
set(data ${CMAKE_MATCH_2})
set(bss ${CMAKE_MATCH_3})
string(REGEX MATCH "\n *([0-9]+)[ \t]+([0-9]+)[ \t]+([0-9]+)[ \t]+[0-9]+[ \t]+[0-9a-f]+[ \t]+\\(TOTALS\\)" _ "${lib_out}")
set(lib_text ${CMAKE_MATCH_1})
set(lib_data ${CMAKE_MATCH_2})
set(lib_bss ${CMAKE_MATCH_3})
math(EXPR flash "${text} + ${data}")
math(EXPR ram "${data} + ${bss}")
set(report "firmware size on ${CPU}
  size probe (library linked, gc-sections, PrecLand<100> static): text ${text} data ${data} bss ${bss}
    flash ${flash} B (target <= 24576), RAM ${ram} B (target <= 8192, stack excluded)
  libperch_firmware.a (all objects, before gc): text ${lib_text} data ${lib_data} bss ${lib_bss}
")
file(WRITE ${REPORT} "${report}")
message(STATUS "${report}")
if(flash GREATER 24576 OR ram GREATER 8192)
  message(FATAL_ERROR "size targets exceeded")
endif()
