# SPDX-License-Identifier: BSD-3-Clause
# perch::firmware — the freestanding precision-landing library.
add_library(perch_firmware STATIC
  src/params.cpp
  src/nav_history.cpp
  src/measurement.cpp
  src/estimator.cpp
  src/pid.cpp
  src/descent.cpp
  src/acquisition.cpp
  src/lost_policy.cpp
  src/controller.cpp
  src/precland.cpp
)
add_library(perch::firmware ALIAS perch_firmware)
target_include_directories(perch_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(perch_firmware PUBLIC cxx_std_17)
# Freestanding by construction: no exceptions, no RTTI, no errno from libm
# (so sqrtf is one instruction on an FPU).
target_compile_options(perch_firmware PRIVATE -fno-exceptions -fno-rtti -fno-math-errno)
perch_target_warnings(perch_firmware)

if(PERCH_BARE_METAL)
  add_subdirectory(port)
else()
  add_subdirectory(tools)
endif()
