# SPDX-License-Identifier: BSD-3-Clause
# perch::companion_link: LANDING_TARGET builder, TIMESYNC estimator,
# heartbeat, the pure MAVLink link core, and the libserial port adapter.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET libserial)

# The LANDING_TARGET builder and its latency hold alone (mavlink + geometry),
# for the HIL lockstep too, which builds and holds its LANDING_TARGETs with
# the code that flies.
add_library(perch_companion_landing_target src/landing_target.cpp src/latency_hold.cpp)
add_library(perch::companion_landing_target ALIAS perch_companion_landing_target)
target_include_directories(perch_companion_landing_target PUBLIC include)
target_link_libraries(perch_companion_landing_target PUBLIC perch::geometry perch::mavlink)
perch_target_warnings(perch_companion_landing_target)

add_library(perch_companion_link
  src/endpoint.cpp
  src/timesync.cpp
  src/streams.cpp
  src/link_core.cpp
  src/plnd_check.cpp
  src/serial_port.cpp)
add_library(perch::companion_link ALIAS perch_companion_link)
target_include_directories(perch_companion_link PUBLIC include)
target_link_libraries(perch_companion_link PUBLIC perch::companion_landing_target perch::companion_config perch::mavlink
                      PRIVATE PkgConfig::LIBSERIAL)
perch_target_warnings(perch_companion_link)
