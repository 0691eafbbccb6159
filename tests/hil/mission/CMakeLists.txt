find_package(nlohmann_json 3 REQUIRED)
if(TARGET perch::hil_mission)
  perch_add_gtest(perch_hil_mission_tests
    SOURCES mission_test.cpp
    LIBS perch::hil_mission nlohmann_json::nlohmann_json
    LABELS hil)
  add_dependencies(perch_hil_mission_tests perch-hil-mission perch-hil)
endif()
