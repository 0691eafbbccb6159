# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the beam simulation (hil/structure): the beam model and its
# exact integration against closed forms, the sensor node.
perch_add_gtest(perch_structure_tests
  SOURCES beam_model_test.cpp sensor_node_test.cpp
  LIBS perch_structure
  LABELS unit)
