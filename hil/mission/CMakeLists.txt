# SPDX-License-Identifier: BSD-3-Clause
# perch::hil_mission — sensor-deployment missions in the HIL: the mission
# world (vehicles, flight controllers, structure, pads, top tags), the
# lockstep runner around the companion's MissionCompanion core, reports, and
# perch-hil-mission (`perch-hil mission`).
# hil/ sub-folders are added in name order: render, sim and realtime come
# later, so they are tested by folder, not by target.
if(NOT TARGET perch::firmware OR NOT TARGET perch::companion_service
   OR NOT TARGET perch::companion_camera
   OR NOT EXISTS ${PERCH_SOURCE_DIR}/hil/render/CMakeLists.txt
   OR NOT EXISTS ${PERCH_SOURCE_DIR}/hil/realtime/CMakeLists.txt)
  return()
endif()
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(perch_hil_mission STATIC
  src/world_config.cpp
  src/mission_world.cpp
  src/delay_line.cpp
  src/mission_report.cpp
  src/mission_runner.cpp
  src/layout_station.cpp)
add_library(perch::hil_mission ALIAS perch_hil_mission)
target_include_directories(perch_hil_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perch_hil_mission
  PUBLIC perch::hil_lockstep perch::fc_hosted_precland perch::render perch::companion_config
         perch::mission perch::companion_service perch_structure_survey
         perch::hil_realtime  # stock_ardupilot_setup.hpp (--fc ardupilot)
  PRIVATE perch::util_yaml yaml-cpp nlohmann_json::nlohmann_json)
perch_target_warnings(perch_hil_mission)

# Real time over a pty with the real perch-companion: hil/realtime's pty,
# child process and frame streamer.
add_library(perch_hil_mission_realtime STATIC src/realtime_mission.cpp)
add_library(perch::hil_mission_realtime ALIAS perch_hil_mission_realtime)
target_link_libraries(perch_hil_mission_realtime
  PUBLIC perch::hil_mission perch::hil_realtime PRIVATE nlohmann_json::nlohmann_json)
perch_target_warnings(perch_hil_mission_realtime)

add_executable(perch-hil-mission src/perch_hil_mission.cpp)
find_package(Threads REQUIRED)
target_link_libraries(perch-hil-mission PRIVATE perch::hil_mission perch::hil_mission_realtime
                      perch::hil_landing nlohmann_json::nlohmann_json Threads::Threads)
perch_target_warnings(perch-hil-mission)
# --realtime starts the perch-companion next to it in bin/.
if(TARGET perch-companion)
  add_dependencies(perch-hil-mission perch-companion)
endif()
# The plotting script sits next to the program that calls it.
configure_file(plots/perch-hil-mission-plots.py ${CMAKE_BINARY_DIR}/bin/perch-hil-mission-plots.py
               COPYONLY)
