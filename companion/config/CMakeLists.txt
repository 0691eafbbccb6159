# SPDX-License-Identifier: BSD-3-Clause
# perch::companion_config: camera calibration, pad layout and camera mount
# files, parsed into validated values (errors name file, line and key).
find_package(OpenCV REQUIRED COMPONENTS core)
find_package(yaml-cpp REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

add_library(perch_companion_config
  src/calibration.cpp
  src/pad.cpp
  src/mount.cpp
  src/camera_geometry.cpp)
add_library(perch::companion_config ALIAS perch_companion_config)
target_include_directories(perch_companion_config PUBLIC include)
target_include_directories(perch_companion_config SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(perch_companion_config PUBLIC ${OpenCV_LIBS} Eigen3::Eigen perch::geometry
                      perch::util PRIVATE perch::util_yaml)
# The default calibration, pad and mount: the source tree's, or for the
# Debian packages (the package preset) /usr/share/perch/companion.
set(PERCH_COMPANION_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data CACHE PATH
    "Folder of the default calibration, pad and mount files compiled into the programs")
target_compile_definitions(perch_companion_config PUBLIC
  PERCH_COMPANION_DATA_DIR="${PERCH_COMPANION_DATA_DIR}")
perch_target_warnings(perch_companion_config)
