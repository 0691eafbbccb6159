# SPDX-License-Identifier: BSD-3-Clause
# perch::companion_service: the whole companion of one vehicle as one pure
# core (MissionCompanion), shared by perch-companion and the HIL lockstep.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core)

add_library(perch_companion_service
  src/nav_history.cpp
  src/sensor_registrar.cpp
  src/mission_companion_config.cpp
  src/mission_companion.cpp)
add_library(perch::companion_service ALIAS perch_companion_service)
target_include_directories(perch_companion_service PUBLIC include)
target_link_libraries(perch_companion_service PUBLIC perch::companion_vision perch::companion_link
                      perch::mission_mavlink Eigen3::Eigen ${OpenCV_LIBS})
perch_target_warnings(perch_companion_service)
