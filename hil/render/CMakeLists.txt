# SPDX-License-Identifier: BSD-3-Clause
# perch::render: what a camera sees of AprilTag pads on a textured ground
# (tests and the HIL harness both use it).
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d imgcodecs)

# The imaging chain's parameters and profiles alone (header-only, no OpenCV),
# for the scenario loader.
add_library(perch_render_imaging INTERFACE)
add_library(perch::render_imaging ALIAS perch_render_imaging)
target_include_directories(perch_render_imaging INTERFACE include)

add_library(perch_render
  src/tag_bitmap.cpp
  src/renderer.cpp
  src/camera_pose.cpp
  src/render_motion.cpp
  src/render_shading.cpp)
add_library(perch::render ALIAS perch_render)
target_include_directories(perch_render PUBLIC include)
target_link_libraries(perch_render PUBLIC perch::render_imaging perch::companion_config perch::geometry
                      ${OpenCV_LIBS})
perch_target_warnings(perch_render)
