# SPDX-License-Identifier: BSD-3-Clause
# Mission: the sensor-deployment state machine (pure core), its YAML loader,
# log/summary writers and position registration math.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)

add_library(perch_mission
  src/command_tracker.cpp
  src/intents.cpp
  src/mission.cpp
  src/mission_failsafe.cpp
  src/mission_location.cpp
  src/mission_start.cpp
  src/mission_log.cpp
  src/durable_log.cpp
  src/mission_yaml.cpp
  src/path.cpp
  src/registration.cpp
)
add_library(perch::mission ALIAS perch_mission)
target_include_directories(perch_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perch_mission PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json perch::util PRIVATE perch::companion_config perch::util_yaml yaml-cpp)
perch_target_warnings(perch_mission)

add_executable(perch-mission apps/perch_mission.cpp)
target_link_libraries(perch-mission PRIVATE perch::mission)
perch_target_warnings(perch-mission)

# The MAVLink adapter: intents <-> MAVLink bytes. A separate target so the
# core never depends on the codec.
if(TARGET perch::mavlink)
  add_library(perch_mission_mavlink src/mavlink_adapter.cpp src/mission_session.cpp)
  add_library(perch::mission_mavlink ALIAS perch_mission_mavlink)
  target_include_directories(perch_mission_mavlink PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(perch_mission_mavlink PUBLIC perch::mission perch::mavlink)
  perch_target_warnings(perch_mission_mavlink)
endif()
