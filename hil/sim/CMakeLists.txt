# SPDX-License-Identifier: BSD-3-Clause
# perch::sim — the pure, deterministic vehicle simulation (no clocks, no I/O).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(perch_sim STATIC
  src/rng.cpp
  src/rigid_body.cpp
  src/rotor.cpp
  src/ground.cpp
  src/wind.cpp
  src/imu.cpp
  src/nav.cpp
  src/rangefinder.cpp
  src/battery.cpp
  src/vehicle.cpp
  src/presets.cpp
  src/simulation.cpp)
add_library(perch::sim ALIAS perch_sim)
target_include_directories(perch_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perch_sim PUBLIC Eigen3::Eigen)
perch_target_warnings(perch_sim)
