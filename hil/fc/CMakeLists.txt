# SPDX-License-Identifier: BSD-3-Clause
# perch::fc — the simulated flight controller's pure core (time injected,
# sensor values and commands in, motor outputs and messages out).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(perch_fc STATIC
  src/control_math.cpp
  src/mixer.cpp
  src/attitude_control.cpp
  src/position_control.cpp
  src/land_detector.cpp
  src/touchdown.cpp
  src/modes.cpp
  src/flight_modes.cpp
  src/mode_guided.cpp
  src/mode_rtl.cpp
  src/flight_controller.cpp
  src/tuning.cpp
  src/params.cpp)
add_library(perch::fc ALIAS perch_fc)
target_include_directories(perch_fc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perch_fc PUBLIC Eigen3::Eigen)
perch_target_warnings(perch_fc)

# The MAVLink endpoint around the core (the real perch::mav codec).
add_library(perch_fc_mavlink STATIC src/mavlink_endpoint.cpp)
add_library(perch::fc_mavlink ALIAS perch_fc_mavlink)
target_link_libraries(perch_fc_mavlink PUBLIC perch::fc perch::mavlink)
perch_target_warnings(perch_fc_mavlink)

# Hosting the firmware precision-landing library (when it is in the tree).
if(TARGET perch::firmware)
  add_library(perch_fc_precland STATIC src/precland_host.cpp)
  add_library(perch::fc_precland ALIAS perch_fc_precland)
  target_link_libraries(perch_fc_precland PUBLIC perch::fc_mavlink perch::firmware)
  perch_target_warnings(perch_fc_precland)
endif()

# Stock ArduCopter's precision landing, rebuilt from its documented
# behaviour (no firmware library): the `--fc ardupilot` baseline.
add_library(perch_fc_ardupilot STATIC src/ac_precland.cpp)
add_library(perch::fc_ardupilot ALIAS perch_fc_ardupilot)
target_link_libraries(perch_fc_ardupilot PUBLIC perch::fc_mavlink)
perch_target_warnings(perch_fc_ardupilot)

# Either of the two behind one interface, for the HIL hosts (hosted_precland.hpp).
if(TARGET perch::firmware)
  add_library(perch_fc_hosted_precland STATIC src/hosted_precland.cpp)
  add_library(perch::fc_hosted_precland ALIAS perch_fc_hosted_precland)
  target_link_libraries(perch_fc_hosted_precland PUBLIC perch::fc_precland perch::fc_ardupilot)
  perch_target_warnings(perch_fc_hosted_precland)
endif()
