# SPDX-License-Identifier: BSD-3-Clause
perch_add_gtest(companion_config_test SOURCES config_test.cpp LIBS perch::companion_config)
find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
perch_add_gtest(companion_vision_test SOURCES vision_test.cpp
                LIBS perch::companion_vision perch::render opencv_imgcodecs)
perch_add_gtest(companion_camera_test SOURCES camera_test.cpp LIBS perch::companion_camera opencv_imgcodecs)
perch_add_gtest(companion_link_test SOURCES link_test.cpp
                LIBS perch::companion_link perch::companion_vision perch::render)
# LandingTarget.DecodedByPerchMavDump decodes the encoder's frame with perch-mav.
add_dependencies(companion_link_test perch-mav)
find_package(nlohmann_json REQUIRED)
perch_add_gtest(companion_apps_test SOURCES apps_test.cpp
                LIBS perch::companion_padtools perch::companion_vision perch::render
                nlohmann_json::nlohmann_json)
add_dependencies(companion_apps_test perch-companion perch-pad)
perch_add_gtest(companion_run_test SOURCES run_test.cpp
                LIBS perch::companion_camera perch::render perch::mavlink)
add_dependencies(companion_run_test perch-companion)
perch_add_gtest(companion_corner_test SOURCES corner_test.cpp
                LIBS perch::companion_vision perch::render)
perch_add_gtest(companion_tracker_test SOURCES tracker_test.cpp
                LIBS perch::companion_vision perch::render)
perch_add_gtest(companion_endpoint_signing_test SOURCES endpoint_signing_test.cpp
                LIBS perch::companion_link)
# Stock ArduCopter: the latency hold, LinkCore by profile, the PLND_* check
# (a pty exchange with the HIL flight controller's endpoint in ardupilot mode).
perch_add_gtest(companion_stock_test SOURCES stock_test.cpp
                LIBS perch::companion_link perch::fc perch::fc_mavlink perch::fc_ardupilot)
