# SPDX-License-Identifier: BSD-3-Clause
perch_add_gtest(firmware_unit_tests
  SOURCES
    test_axis_filter.cpp
    test_nav_history.cpp
    test_estimator_rejections.cpp
    test_params.cpp
    test_estimator_synthetic.cpp
    test_setpoints.cpp
    test_lost_policy.cpp
    test_closed_loop.cpp
    test_acquisition.cpp
    test_measurement.cpp
    synthetic.cpp
  LIBS perch::firmware
  LABELS unit)

# Writes firmware/tools/fixtures/flight_3s.jsonl (committed; see README).
add_executable(perch-fw-make-fixture make_replay_fixture.cpp synthetic.cpp)
target_link_libraries(perch-fw-make-fixture PRIVATE perch_fw_replay)
perch_target_warnings(perch-fw-make-fixture)

find_package(nlohmann_json REQUIRED)
perch_add_gtest(firmware_replay_tests
  SOURCES test_replay_tool.cpp
  LIBS nlohmann_json::nlohmann_json
  LABELS unit)
# The tests run the host programs.
add_dependencies(firmware_replay_tests perch-replay perch-fw-params-md perch-fw-fixture-to-c)
