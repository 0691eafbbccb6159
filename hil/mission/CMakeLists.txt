# perch::hil_mission — sensor-deployment missions in the HIL: the mission
# world (vehicles, flight controllers, structure, pads, top tags), the
# lockstep runner around the companion's MissionCompanion core, reports, and
# perch-hil-mission (`perch-hil mission`).
# hil/ sub-folders are added in name order: render, sim and realtime come
# later, so they are tested by folder, not by target.
if(NOT TARGET perch::firmware OR NOT TARGET perch::companion_config
   OR NOT EXISTS ${PERCH_SOURCE_DIR}/hil/render/CMakeLists.txt)
  return()
endif()
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(perch_hil_mission STATIC
  src/world_config.cpp
  src/mission_world.cpp
  src/delay_line.cpp
  src/mission_report.cpp)
add_library(perch::hil_mission ALIAS perch_hil_mission)
target_include_directories(perch_hil_mission PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perch_hil_mission
  PUBLIC perch::hil_lockstep perch::fc_precland perch::render perch::companion_config
         perch::mission
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json)
perch_target_warnings(perch_hil_mission)
