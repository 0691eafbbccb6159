# SPDX-License-Identifier: BSD-3-Clause
# Runs a test image under qemu-system-arm (semihosting output to a file) and compares
# its output with the host's expected output within float tolerance.
execute_process(
  COMMAND ${QEMU} -machine ${MACHINE} -cpu ${CPU} -nographic -monitor none -serial none
          -chardev file,id=semihosting,path=${OUTPUT}
          -semihosting-config enable=on,target=native,chardev=semihosting -kernel ${IMAGE}
  INPUT_FILE /dev/null OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 150)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "qemu ${MACHINE} exited with '${rc}': ${err}")
endif()
execute_process(COMMAND ${PYTHON} ${COMPARE} ${OUTPUT} ${EXPECTED} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${MACHINE} output ${OUTPUT} differs from ${EXPECTED}")
endif()
