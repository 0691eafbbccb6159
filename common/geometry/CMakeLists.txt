# SPDX-License-Identifier: BSD-3-Clause
# perch::geometry: the camera model (plumb-bob projection, field of view),
# camera and body poses, the pad measurement a LANDING_TARGET is built from,
# the visibility of a pad's tags, and AprilTag bitmaps. Used by the companion
# and by hil/render alike, so that onboard code never links the simulator.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
# libapriltag only for its family code tables (tag_bitmap.cpp).
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)

add_library(perch_geometry
  src/camera_model.cpp
  src/camera_pose.cpp
  src/pad_view.cpp
  src/tag_bitmap.cpp)
add_library(perch::geometry ALIAS perch_geometry)
target_include_directories(perch_geometry PUBLIC include)
target_include_directories(perch_geometry SYSTEM PRIVATE /usr/include/apriltag)
target_link_libraries(perch_geometry PUBLIC Eigen3::Eigen PRIVATE PkgConfig::APRILTAG)
perch_target_warnings(perch_geometry)
