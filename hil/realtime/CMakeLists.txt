# SPDX-License-Identifier: BSD-3-Clause
# perch::hil_realtime — the real-time HIL over a pseudo-terminal: the
# simulated flight controller on the pty master, the real perch-companion as
# a child process, frames over the UNIX-socket frame channel.
# (hil/ sub-folders are added in name order, so only targets from earlier
# top-level components can be tested here.)
if(NOT TARGET perch::firmware OR NOT TARGET perch::companion_camera)
  return()
endif()
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(perch_hil_realtime STATIC
  src/pty.cpp
  src/byte_faults.cpp
  src/child_process.cpp
  src/frame_streamer.cpp
  src/realtime_run.cpp
  src/realtime_json.cpp
  src/stock_ardupilot_setup.cpp
  src/clock.cpp)
add_library(perch::hil_realtime ALIAS perch_hil_realtime)
target_include_directories(perch_hil_realtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perch_hil_realtime
  PUBLIC perch::hil_landing perch::fc_hosted_precland perch::render perch::companion_camera
         perch::companion_link Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)
perch_target_warnings(perch_hil_realtime)

add_executable(perch-hil-land src/perch_hil_realtime.cpp)
target_link_libraries(perch-hil-land PRIVATE perch::hil_realtime perch::mavlink_keys)
perch_target_warnings(perch-hil-land)
# The companion it starts sits next to it in bin/.
if(TARGET perch-companion)
  add_dependencies(perch-hil-land perch-companion)
endif()
