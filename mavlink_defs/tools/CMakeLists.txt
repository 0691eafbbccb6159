# SPDX-License-Identifier: BSD-3-Clause
# Host-only tools of mavlink_defs: JSON conversion and perch-mav.
find_package(nlohmann_json REQUIRED)

add_library(perch_mavlink_json STATIC json_codec.cpp)
add_library(perch::mavlink_json ALIAS perch_mavlink_json)
target_include_directories(perch_mavlink_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(perch_mavlink_json PUBLIC perch::mavlink nlohmann_json::nlohmann_json)
perch_target_warnings(perch_mavlink_json)

add_executable(perch-mav perch_mav.cpp serial_source.cpp)
target_link_libraries(perch-mav PRIVATE perch::mavlink_json)
perch_target_warnings(perch-mav)

# Signing key files and the wall clock for signing (no JSON): what the
# companion and the HIL flight controller link to enable signing.
add_library(perch_mavlink_keys STATIC signing_key_file.cpp)
add_library(perch::mavlink_keys ALIAS perch_mavlink_keys)
target_include_directories(perch_mavlink_keys PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(perch_mavlink_keys PUBLIC perch::mavlink)
perch_target_warnings(perch_mavlink_keys)
target_link_libraries(perch-mav PRIVATE perch::mavlink_keys)
