# SPDX-License-Identifier: BSD-3-Clause
# perch::companion_vision: AprilTag detection (libapriltag), region tracking,
# multi-tag pad pose (OpenCV PnP) and the pure per-frame pipeline.
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d video)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)

add_library(perch_companion_vision
  src/detector.cpp
  src/corner_refiner.cpp
  src/region_tracker.cpp
  src/pose_solver.cpp
  src/tag_gate.cpp
  src/attitude_file.cpp
  src/pipeline.cpp
  src/pad_measurement.cpp)
add_library(perch::companion_vision ALIAS perch_companion_vision)
target_include_directories(perch_companion_vision PUBLIC include)
target_include_directories(perch_companion_vision SYSTEM PRIVATE /usr/include/apriltag)
target_link_libraries(perch_companion_vision PUBLIC perch::companion_config ${OpenCV_LIBS}
                      PRIVATE PkgConfig::APRILTAG)
perch_target_warnings(perch_companion_vision)
