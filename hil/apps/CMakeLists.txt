# SPDX-License-Identifier: BSD-3-Clause
# hil/apps: the closed-loop libraries (simulated vehicle + flight controller
# + firmware library host) and the perch-hil programs.
find_package(Threads REQUIRED)
add_subdirectory(lockstep)

add_executable(perch-hil src/perch_hil.cpp)
perch_target_warnings(perch-hil)

if(TARGET perch::firmware)
  add_executable(perch-hil-campaign src/perch_hil_campaign.cpp)
  target_link_libraries(perch-hil-campaign PRIVATE perch::hil_landing Threads::Threads)
  perch_target_warnings(perch-hil-campaign)
  add_executable(perch-hil-lockstep src/perch_hil_lockstep.cpp)
  target_link_libraries(perch-hil-lockstep PRIVATE perch::hil_landing)
  if(PERCH_HIL_VISION)
    foreach(t perch-hil-campaign perch-hil-lockstep)
      target_link_libraries(${t} PRIVATE perch::hil_vision)
      target_compile_definitions(${t} PRIVATE PERCH_HIL_VISION=1)
    endforeach()
  endif()
  perch_target_warnings(perch-hil-lockstep)
endif()
# The plotting script sits next to the programs that call it.
configure_file(plots/perch-hil-plots.py ${CMAKE_BINARY_DIR}/bin/perch-hil-plots.py COPYONLY)
