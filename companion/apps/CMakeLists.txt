# SPDX-License-Identifier: BSD-3-Clause
# perch-companion (detect, run, mission) and perch-pad (check, render), with the pad
# tools they share in a small library so that tests can call them.
find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
find_package(ZLIB REQUIRED)

add_library(perch_companion_padtools src/pad_coverage.cpp src/pad_print.cpp src/png_gray.cpp)
add_library(perch::companion_padtools ALIAS perch_companion_padtools)
target_include_directories(perch_companion_padtools PUBLIC include)
target_link_libraries(perch_companion_padtools PUBLIC perch::companion_config perch::geometry
                      opencv_core opencv_imgproc PRIVATE ZLIB::ZLIB)
perch_target_warnings(perch_companion_padtools)

add_executable(perch-companion src/perch_companion.cpp src/detect_command.cpp
               src/run_command.cpp src/frame_worker.cpp src/mission_command.cpp src/serial_link.cpp
               src/signing_option.cpp src/stock_ardupilot.cpp)
target_link_libraries(perch-companion PRIVATE perch::companion_vision perch::companion_camera
                      perch::companion_link perch::companion_service perch::mavlink_keys
                      nlohmann_json::nlohmann_json)
perch_target_warnings(perch-companion)

add_executable(perch-pad src/perch_pad.cpp)
target_link_libraries(perch-pad PRIVATE perch::companion_padtools)
perch_target_warnings(perch-pad)

# The service (issue 17): /etc/perch/companion.yaml (service_config), the
# sd_notify watchdog and the console tee (service_runtime), in a library so
# that tests can call them; `perch-companion doctor`.
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
add_library(perch_companion_service_config src/service_config.cpp src/service_runtime.cpp)
add_library(perch::companion_service_config ALIAS perch_companion_service_config)
target_include_directories(perch_companion_service_config PUBLIC src)
# The one YAML reader (companion/util: file:line: key errors).
target_link_libraries(perch_companion_service_config PUBLIC perch::companion_config
                      PRIVATE perch::util_yaml perch::mavlink_keys Threads::Threads)
perch_target_warnings(perch_companion_service_config)
target_sources(perch-companion PRIVATE src/service_main.cpp src/doctor_command.cpp
               src/doctor_link.cpp)
target_link_libraries(perch-companion PRIVATE perch::companion_service_config
                      perch::companion_padtools)
