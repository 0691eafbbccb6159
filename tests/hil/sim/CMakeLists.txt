# SPDX-License-Identifier: BSD-3-Clause
find_package(nlohmann_json 3 REQUIRED)
if(TARGET perch::hil_landing)
  perch_add_gtest(perch_hil_lockstep_tests
    SOURCES lockstep_test.cpp
    LIBS perch::hil_landing nlohmann_json::nlohmann_json
    LABELS hil)
  add_dependencies(perch_hil_lockstep_tests perch-hil perch-hil-campaign perch-hil-lockstep)
  perch_add_gtest(perch_hil_campaign_shard_tests
    SOURCES campaign_shard_test.cpp
    LIBS perch::hil_landing nlohmann_json::nlohmann_json
    LABELS hil)
  add_dependencies(perch_hil_campaign_shard_tests perch-hil perch-hil-campaign)
  perch_add_gtest(perch_hil_acquisition_tests
    SOURCES acquisition_test.cpp
    LIBS perch::hil_landing
    LABELS hil)
endif()
if(TARGET perch::hil_vision)
  perch_add_gtest(perch_hil_rendered_faults_tests
    SOURCES rendered_faults_test.cpp
    LIBS perch::hil_vision
    LABELS hil)
endif()
