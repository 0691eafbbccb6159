# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the scenario files and their loader (hil/scenarios).
perch_add_gtest(perch_hil_scenario_tests
  SOURCES scenario_test.cpp
  LIBS perch::hil_lockstep)
