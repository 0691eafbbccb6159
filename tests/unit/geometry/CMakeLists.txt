# SPDX-License-Identifier: BSD-3-Clause
# perch::geometry against OpenCV's own projection and libapriltag's bitmaps.
find_package(OpenCV REQUIRED COMPONENTS core calib3d)
perch_add_gtest(geometry_test SOURCES geometry_test.cpp
                LIBS perch::geometry perch::companion_config ${OpenCV_LIBS})
