# SPDX-License-Identifier: BSD-3-Clause
# perch::companion_camera: frame sources and the capture thread. The HIL
# frame channel (unix:PATH) is in the library; the sources that need
# OpenCV's image and video I/O (V4L2 device, video file, image folder) are
# the module perch_camera_io.so, loaded on first use (camera_io.hpp), so that
# programs link only OpenCV's core modules.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
find_package(Threads REQUIRED)
include(GNUInstallDirs)

set(PERCH_CAMERA_IO_INSTALL_DIR "${CMAKE_INSTALL_FULL_LIBDIR}/perch")

add_library(perch_camera_io MODULE src/camera_io_module.cpp)
set_target_properties(perch_camera_io PROPERTIES
  PREFIX "" OUTPUT_NAME perch_camera_io
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(perch_camera_io PRIVATE include
  $<TARGET_PROPERTY:perch::companion_config,INTERFACE_INCLUDE_DIRECTORIES>)
target_include_directories(perch_camera_io SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(perch_camera_io PRIVATE opencv_core opencv_imgproc opencv_imgcodecs
                      opencv_videoio)
perch_target_warnings(perch_camera_io)

add_library(perch_companion_camera
  src/sources.cpp
  src/frame_channel.cpp
  src/capture_thread.cpp)
add_library(perch::companion_camera ALIAS perch_companion_camera)
target_include_directories(perch_companion_camera PUBLIC include)
target_compile_definitions(perch_companion_camera PRIVATE
  PERCH_CAMERA_IO_INSTALL_DIR="${PERCH_CAMERA_IO_INSTALL_DIR}"
  PERCH_CAMERA_IO_BUILD_DIR="${CMAKE_BINARY_DIR}/bin")
target_link_libraries(perch_companion_camera PUBLIC perch::companion_config opencv_core
                      Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
# Whatever links the camera library can open every source: the module is
# built with it.
add_dependencies(perch_companion_camera perch_camera_io)
perch_target_warnings(perch_companion_camera)
