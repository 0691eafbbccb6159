# SPDX-License-Identifier: BSD-3-Clause
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)
perch_add_gtest(render_test SOURCES render_test.cpp LIBS perch::render PkgConfig::APRILTAG)
target_include_directories(render_test SYSTEM PRIVATE /usr/include/apriltag)
# The synthetic camera against the rendered one (real libapriltag through the
# companion's pipeline).
if(TARGET perch::hil_lockstep AND TARGET perch::companion_vision)
  perch_add_gtest(camera_agreement_test SOURCES camera_agreement_test.cpp
                  LIBS perch::hil_lockstep perch::render perch::companion_vision)
endif()
perch_add_gtest(imaging_test SOURCES imaging_test.cpp LIBS perch::render perch::hil_scenario)
