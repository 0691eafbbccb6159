# SPDX-License-Identifier: BSD-3-Clause
find_package(nlohmann_json 3 REQUIRED)
if(TARGET perch::hil_mission)
  perch_add_gtest(perch_hil_mission_tests
    SOURCES mission_test.cpp
    LIBS perch::hil_mission nlohmann_json::nlohmann_json
    LABELS hil)
  add_dependencies(perch_hil_mission_tests perch-hil-mission perch-hil)
endif()

# Kill anywhere (bounded): 4 missions, each SIGKILLed at random instants and
# resumed until done; every location finished exactly once (the long run is
# a command: hil/mission/README.md).
if(TARGET perch-hil-mission)
  add_test(NAME perch_hil_mission_kill_anywhere
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_anywhere.sh 4 5 1 6)
  set_tests_properties(perch_hil_mission_kill_anywhere PROPERTIES
    ENVIRONMENT "PERCH_BIN=${CMAKE_BINARY_DIR}/bin" LABELS hil TIMEOUT 300)
endif()
