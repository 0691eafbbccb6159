# SPDX-License-Identifier: BSD-3-Clause
# perch: precision landing of sensor-carrying multirotors on AprilTag pads.
#
# One project, three programs (firmware library, companion service, HIL
# harness) and their shared MAVLink contract. Cross builds for Cortex-M use the
# arm-none-eabi toolchain file and configure the freestanding parts only; the
# arm64 Linux cross build (cmake/aarch64-linux-gnu.cmake) configures all of it.
cmake_minimum_required(VERSION 3.25)
project(perch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(PerchWarnings)
include(PerchVersion)

option(PERCH_BUILD_TESTS "Build unit, HIL and fuzz tests" ON)
option(PERCH_BUILD_BENCH "Build Google Benchmark programs" ON)
option(PERCH_SANITIZE "Build with AddressSanitizer and UBSan" OFF)

if(PERCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every program lands in <build>/bin, so the README's commands find them in
# build/bin for the default preset.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(PERCH_SOURCE_DIR ${PROJECT_SOURCE_DIR})

# Bare metal (Cortex-M, CMAKE_SYSTEM_NAME Generic), not any cross build: the
# arm64 Linux cross build is a whole host build for another CPU.
if(CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(PERCH_BARE_METAL ON)
else()
  set(PERCH_BARE_METAL OFF)
endif()

if(PERCH_BARE_METAL)
  # Freestanding targets: the codec runtime, the filter library, the
  # bare-metal port and its tests (run under qemu-system-arm).
  enable_testing()
  add_subdirectory(mavlink_defs)
  add_subdirectory(firmware)
  return()
endif()

# Hosted builds do not fuse a*b+c into one rounding (-ffp-contract=off), so a
# replay, a campaign seed or a test fixture gives the same bytes on an arm64
# companion computer as on an x86-64 desktop: GCC fuses on aarch64 by default
# (the firmware replay fixture then differed in the sixth digit of the NIS).
# The x86-64 baseline has no FMA, so there the flag would change nothing and
# is left out. Bare-metal builds keep contraction: on Cortex-M4F/M7 VFMA is
# smaller and faster, and nothing there is compared with a desktop fixture
# byte for byte.
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64|i[3-6]86)$")
  add_compile_options(-ffp-contract=off)
endif()

enable_testing()
include(PerchTesting)
include(PerchComponents)

# In dependency order: the wire contract, the flight-controller library, what
# onboard code and the simulator share (common/), the onboard service, the
# simulator that joins them. Each folder lists its own components explicitly
# (perch_add_components), and configuring fails if a folder with a
# CMakeLists.txt is left out.
add_subdirectory(mavlink_defs)
add_subdirectory(firmware)
add_subdirectory(common)
add_subdirectory(companion)
add_subdirectory(hil)

if(PERCH_BUILD_TESTS OR PERCH_BUILD_BENCH)
  add_subdirectory(tests)
endif()

# Packaging (issue 17): --version on every program, install rules, CPack.
perch_add_version_options()
add_subdirectory(packaging)

# arm64 under qemu-user: tests that start a program start it emulated.
perch_add_emulator_wrappers()
