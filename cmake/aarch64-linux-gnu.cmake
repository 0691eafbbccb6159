# SPDX-License-Identifier: BSD-3-Clause
# Toolchain file for 64-bit Arm Linux (the companion computers: Raspberry Pi
# 4/5, Jetson) with Debian's cross compiler (crossbuild-essential-arm64,
# gcc 12, its own C library in /usr/aarch64-linux-gnu) against the folder of
# Debian 12 arm64 packages that cmake/arm64-sysroot.sh makes. Programs and
# tests run under qemu-user (qemu-aarch64 -L <folder>); CTest and GoogleTest's
# discovery go through CMAKE_CROSSCOMPILING_EMULATOR.
#
#   PERCH_ARM64_SYSROOT   the folder (default: $ENV{PERCH_ARM64_SYSROOT}, else
#                         ${XDG_CACHE_HOME:-$HOME/.cache}/perch/sysroot-arm64,
#                         as in cmake/arm64-sysroot.sh)
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
list(APPEND CMAKE_TRY_COMPILE_PLATFORM_VARIABLES PERCH_ARM64_SYSROOT)

if(NOT PERCH_ARM64_SYSROOT)
  if(DEFINED ENV{PERCH_ARM64_SYSROOT} AND NOT "$ENV{PERCH_ARM64_SYSROOT}" STREQUAL "")
    set(PERCH_ARM64_SYSROOT "$ENV{PERCH_ARM64_SYSROOT}")
  elseif(DEFINED ENV{XDG_CACHE_HOME} AND NOT "$ENV{XDG_CACHE_HOME}" STREQUAL "")
    set(PERCH_ARM64_SYSROOT "$ENV{XDG_CACHE_HOME}/perch/sysroot-arm64")
  else()
    set(PERCH_ARM64_SYSROOT "$ENV{HOME}/.cache/perch/sysroot-arm64")
  endif()
endif()
set(PERCH_ARM64_SYSROOT "${PERCH_ARM64_SYSROOT}" CACHE PATH
    "Folder of unpacked Debian 12 arm64 packages (cmake/arm64-sysroot.sh)")
if(NOT EXISTS "${PERCH_ARM64_SYSROOT}/.perch-sysroot")
  message(FATAL_ERROR "arm64: no sysroot at ${PERCH_ARM64_SYSROOT}; "
                      "make it with `sh cmake/arm64-sysroot.sh` (same PERCH_ARM64_SYSROOT)")
endif()
set(_perch_root "${PERCH_ARM64_SYSROOT}")

# Not CMAKE_SYSROOT: the C library and libstdc++ headers are the cross
# compiler's own; the folder holds only perch's dependencies (no libc6-dev),
# so its include folder can be a system include folder without shadowing
# the C library's headers (libapriltag's pkg-config file names none).
set(CMAKE_FIND_ROOT_PATH "${_perch_root}" /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_C_STANDARD_INCLUDE_DIRECTORIES "${_perch_root}/usr/include")
set(CMAKE_CXX_STANDARD_INCLUDE_DIRECTORIES "${_perch_root}/usr/include")

# The libraries' own dependencies (libgdal behind imgcodecs, ffmpeg behind
# videoio, ...) are found by the linker in the folder, never on the host.
set(_perch_rpath_link
    "${_perch_root}/usr/lib/aarch64-linux-gnu:${_perch_root}/lib/aarch64-linux-gnu:${_perch_root}/usr/lib")
foreach(kind EXE SHARED MODULE)
  set(CMAKE_${kind}_LINKER_FLAGS_INIT "-Wl,-rpath-link,${_perch_rpath_link}")
endforeach()

# pkg-config reads the folder's .pc files and prefixes their paths with it.
set(ENV{PKG_CONFIG_SYSROOT_DIR} "${_perch_root}")
set(ENV{PKG_CONFIG_LIBDIR}
    "${_perch_root}/usr/lib/aarch64-linux-gnu/pkgconfig:${_perch_root}/usr/share/pkgconfig")
set(ENV{PKG_CONFIG_PATH} "")

set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L "${_perch_root}")
