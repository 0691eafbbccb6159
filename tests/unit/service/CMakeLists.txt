# SPDX-License-Identifier: BSD-3-Clause
if(TARGET perch::companion_service AND TARGET perch::render)
  perch_add_gtest(perch_companion_service_tests
    SOURCES test_mission_companion.cpp test_registration_flight.cpp test_companion_config.cpp
            test_nav_history.cpp
    LIBS perch::companion_service perch::render
    LABELS unit)
  target_include_directories(perch_companion_service_tests PRIVATE
    ${PERCH_SOURCE_DIR}/tests/unit/mission)
endif()

if(TARGET perch-companion)
  perch_add_gtest(perch_companion_mission_program_tests
    SOURCES test_mission_program.cpp
    LIBS perch::companion_service perch::companion_camera perch::render
    LABELS unit)
  add_dependencies(perch_companion_mission_program_tests perch-companion)
endif()
