# SPDX-License-Identifier: BSD-3-Clause
# Scenario files (YAML) and their validating loader, perch::hil_scenario.
find_package(yaml-cpp REQUIRED)

add_library(perch_hil_scenario STATIC src/scenario.cpp src/scenario_yaml.cpp)
add_library(perch::hil_scenario ALIAS perch_hil_scenario)
target_include_directories(perch_hil_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perch_hil_scenario PUBLIC perch::render_imaging perch::util PRIVATE perch::util_yaml yaml-cpp)
perch_target_warnings(perch_hil_scenario)
