# SPDX-License-Identifier: BSD-3-Clause
# Beam + accelerometer/wireless-node simulation (issue 7) and the program perch-hil-beam.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)

add_library(perch_structure
  src/beam.cpp
  src/beam_sim.cpp
  src/butterworth.cpp
  src/experiment.cpp
  src/modal_oscillator.cpp
  src/record_csv.cpp
  src/sensor_node.cpp)
target_include_directories(perch_structure PUBLIC include)
target_link_libraries(perch_structure PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
perch_target_warnings(perch_structure)

add_executable(perch-hil-beam apps/perch_hil_beam.cpp)
# The mission logs are read by the analysis' parser (one parser for both programs).
target_link_libraries(perch-hil-beam PRIVATE perch_structure perch_modal nlohmann_json::nlohmann_json)
perch_target_warnings(perch-hil-beam)

# The adaptive survey (issue 18): setups simulated on demand, identified and planned; used by
# the HIL's layout station and the layout benchmark.
add_library(perch_structure_survey src/survey.cpp)
target_link_libraries(perch_structure_survey PUBLIC perch_structure perch_modal)
perch_target_warnings(perch_structure_survey)
