# SPDX-License-Identifier: BSD-3-Clause
perch_add_gtest(perch_sim_unit_tests
  SOURCES rng_test.cpp rigid_body_test.cpp vehicle_test.cpp wind_test.cpp sensors_test.cpp
          simulation_test.cpp
  LIBS perch::sim)

perch_add_gtest(perch_fc_unit_tests
  SOURCES fc_core_test.cpp fc_closed_loop_test.cpp fc_touchdown_test.cpp fc_raised_home_test.cpp
  LIBS perch::hil_lockstep)

perch_add_gtest(perch_hil_scenario_tests
  SOURCES scenario_test.cpp
  LIBS perch::hil_lockstep)

perch_add_gtest(perch_fc_mavlink_tests
  SOURCES fc_mavlink_test.cpp
  LIBS perch::hil_lockstep perch::fc_mavlink perch::companion_link)

perch_add_gtest(perch_fc_ardupilot_tests
  SOURCES ac_precland_test.cpp
  LIBS perch::fc_ardupilot)

perch_add_gtest(perch_fc_ardupilot_lockstep_tests
  SOURCES fc_ardupilot_lockstep_test.cpp
  LIBS perch::hil_landing)

# The real-time HIL's clock helpers: unit tests (no pty, no companion), so
# here rather than in tests/hil, which the ASan build leaves out.
if(TARGET perch::hil_realtime)
  perch_add_gtest(perch_hil_clock_tests
    SOURCES hil_clock_test.cpp
    LIBS perch::hil_realtime)
endif()
