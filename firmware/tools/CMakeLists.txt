# SPDX-License-Identifier: BSD-3-Clause
# Host tools around the firmware library: perch-replay and the generators of
# the README parameter reference and of the Cortex-M replay fixture.
find_package(nlohmann_json REQUIRED)

add_library(perch_fw_replay STATIC replay_core.cpp replay_json.cpp)
target_include_directories(perch_fw_replay PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(perch_fw_replay PUBLIC perch::firmware PRIVATE nlohmann_json::nlohmann_json)
perch_target_warnings(perch_fw_replay)

add_executable(perch-replay perch_replay.cpp)
target_link_libraries(perch-replay PRIVATE perch_fw_replay)
perch_target_warnings(perch-replay)

add_executable(perch-fw-fixture-to-c fixture_to_c.cpp)
target_link_libraries(perch-fw-fixture-to-c PRIVATE perch_fw_replay)
perch_target_warnings(perch-fw-fixture-to-c)

add_executable(perch-fw-params-md params_md.cpp)
target_link_libraries(perch-fw-params-md PRIVATE perch::firmware)
perch_target_warnings(perch-fw-params-md)
