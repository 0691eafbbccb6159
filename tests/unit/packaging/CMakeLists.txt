# SPDX-License-Identifier: BSD-3-Clause
# Packaging and service (issue 17): the service configuration, the sd_notify
# and console-tee runtime, --version, doctor against broken and good set-ups
# (a pty without a flight controller, and perch-hil-land's pty flight
# controller and frame channel), and the install tree.
perch_add_gtest(packaging_service_test SOURCES service_test.cpp
                LIBS perch::companion_service_config perch::version)
add_dependencies(packaging_service_test perch-companion)
if(TARGET perch::hil_realtime AND TARGET perch-hil-land)
  perch_add_gtest(packaging_doctor_test SOURCES doctor_test.cpp
                  LIBS perch::hil_realtime perch::companion_config
                  LABELS hil)
  add_dependencies(packaging_doctor_test perch-companion perch-hil-land)
endif()
# The install tree as an integrator uses it: an instrumented (sanitizer)
# library cannot be linked by the plain consumer project, so only the
# uninstrumented builds check it.
if(NOT PERCH_SANITIZE)
  add_test(NAME packaging_install
           COMMAND sh ${PERCH_SOURCE_DIR}/cmake/check-install.sh ${CMAKE_BINARY_DIR}
                   ${PROJECT_VERSION})
  set_tests_properties(packaging_install PROPERTIES LABELS unit)
endif()
# Every tracked source file carries its licence line (cmake/add-spdx.sh;
# skipped, status 77, outside a git checkout, e.g. in a source tarball).
add_test(NAME packaging_spdx_lines COMMAND sh ${PERCH_SOURCE_DIR}/cmake/add-spdx.sh --check)
set_tests_properties(packaging_spdx_lines PROPERTIES LABELS unit SKIP_RETURN_CODE 77)
