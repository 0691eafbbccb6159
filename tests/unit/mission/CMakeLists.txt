# SPDX-License-Identifier: BSD-3-Clause
perch_add_gtest(perch_mission_tests
  SOURCES
    test_command_tracker.cpp
    test_path.cpp
    test_mission_sequence.cpp
    test_mission_commands.cpp
    test_mission_locations.cpp
    test_mission_acquisition.cpp
    test_mission_failsafes.cpp
    test_mission_layout.cpp
    test_mission_restart.cpp
    test_mission_home.cpp
    test_two_vehicles.cpp
    test_mission_yaml.cpp
    test_mission_log.cpp
    test_durable_log.cpp
    test_registration.cpp
  LIBS perch::mission
)

if(TARGET perch::mission_mavlink)
  perch_add_gtest(perch_mission_mavlink_tests
    SOURCES test_mavlink_adapter.cpp
    LIBS perch::mission_mavlink
  )
endif()

# The committed HIL missions pass `perch-mission check`, and a broken one fails it.
add_test(NAME perch_mission_check_hil_missions
  COMMAND perch-mission check ${PERCH_SOURCE_DIR}/hil/missions/beam-one-uav.yaml
          ${PERCH_SOURCE_DIR}/hil/missions/beam-two-uav.yaml
          ${PERCH_SOURCE_DIR}/hil/missions/beam-adaptive.yaml)
add_test(NAME perch_mission_check_rejects_bad_file
  COMMAND perch-mission check ${CMAKE_CURRENT_SOURCE_DIR}/data/bad-mission.yaml)
set_tests_properties(perch_mission_check_rejects_bad_file PROPERTIES
  WILL_FAIL TRUE LABELS unit)
set_tests_properties(perch_mission_check_hil_missions PROPERTIES LABELS unit)
