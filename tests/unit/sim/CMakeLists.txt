# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the vehicle simulation (hil/sim).
perch_add_gtest(perch_sim_unit_tests
  SOURCES rng_test.cpp rigid_body_test.cpp vehicle_test.cpp wind_test.cpp sensors_test.cpp
          simulation_test.cpp
  LIBS perch::sim)
