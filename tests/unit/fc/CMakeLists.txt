# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the flight-controller stand-in (hil/fc): its modes and
# controllers, touchdown, MAVLink endpoint, stock ArduCopter's precision
# landing, and both in the lockstep loop.
perch_add_gtest(perch_fc_unit_tests
  SOURCES fc_core_test.cpp fc_closed_loop_test.cpp fc_touchdown_test.cpp fc_raised_home_test.cpp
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
