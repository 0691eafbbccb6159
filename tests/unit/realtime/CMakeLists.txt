# SPDX-License-Identifier: BSD-3-Clause
# The real-time HIL's clock helpers (hil/realtime): unit tests (no pty, no
# companion), so here rather than in tests/hil/realtime, which the ASan
# build leaves out.
if(TARGET perch::hil_realtime)
  perch_add_gtest(perch_hil_clock_tests
    SOURCES hil_clock_test.cpp
    LIBS perch::hil_realtime)
endif()
