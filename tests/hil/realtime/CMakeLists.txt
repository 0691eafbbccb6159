# SPDX-License-Identifier: BSD-3-Clause
find_package(nlohmann_json 3 REQUIRED)
if(TARGET perch::hil_realtime)
  perch_add_gtest(perch_hil_realtime_tests
    SOURCES realtime_test.cpp
    LIBS perch::hil_realtime nlohmann_json::nlohmann_json
    LABELS hil)
  add_dependencies(perch_hil_realtime_tests perch-hil-land perch-companion)
endif()
