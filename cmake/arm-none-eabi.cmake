# SPDX-License-Identifier: BSD-3-Clause
# Toolchain file for Debian's gcc-arm-none-eabi (12.x) and newlib-nano.
#
#   PERCH_ARM_CPU=cortex-m4f: -mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard
#   PERCH_ARM_CPU=cortex-m7:  -mcpu=cortex-m7 -mfpu=fpv5-d16    -mfloat-abi=hard
# C++ is built without exceptions and RTTI; sections per function so the
# linker drops what is unused.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES PERCH_ARM_CPU)

if(NOT PERCH_ARM_CPU)
  set(PERCH_ARM_CPU cortex-m4f)
endif()
if(PERCH_ARM_CPU STREQUAL "cortex-m4f")
  set(_perch_cpu_flags "-mcpu=cortex-m4 -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
elseif(PERCH_ARM_CPU STREQUAL "cortex-m7")
  set(_perch_cpu_flags "-mcpu=cortex-m7 -mfpu=fpv5-d16 -mfloat-abi=hard")
else()
  message(FATAL_ERROR "PERCH_ARM_CPU must be cortex-m4f or cortex-m7, not '${PERCH_ARM_CPU}'")
endif()

set(_perch_common "${_perch_cpu_flags} -mthumb -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${_perch_common}")
set(CMAKE_CXX_FLAGS_INIT
    "${_perch_common} -fno-exceptions -fno-rtti -fno-threadsafe-statics -fno-use-cxa-atexit")
set(CMAKE_ASM_FLAGS_INIT "${_perch_cpu_flags} -mthumb")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${_perch_cpu_flags} -mthumb -Wl,--gc-sections --specs=nano.specs")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
