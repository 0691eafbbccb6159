# SPDX-License-Identifier: BSD-3-Clause
# Unit tests of the FDD analysis (companion/modal), on records from the beam
# simulation (hil/structure; its own tests are in tests/unit/structure).
perch_add_gtest(perch_modal_tests
  SOURCES
    welch_sdof_test.cpp
    record_parse_test.cpp
    stitch_test.cpp
    planner_test.cpp
    adaptive_test.cpp
    mission_log_test.cpp
    beam_identification_test.cpp
    programs_test.cpp
    test_support.cpp
  LIBS perch_structure perch_modal
  LABELS unit)
# The end-to-end cases run the programs and the plotting script from the build's bin folder.
add_dependencies(perch_modal_tests perch-hil-beam perch-modal)
