# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets for the loaders (fuzz preset, clang): calibration (both
# dialects), pad, mount, mission/fleet, the mission log read back for a
# resume, and the image folder reader. The loaders' sources are compiled into
# each target so that they carry the coverage and sanitizer instrumentation.
# Run by cmake/test-fuzz.sh.
if(NOT PERCH_FUZZ)
  return()
endif()
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc videoio)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
               -fno-omit-frame-pointer)
set(util_src ${PERCH_SOURCE_DIR}/companion/util/src/yaml_reader.cpp)
set(config_src ${PERCH_SOURCE_DIR}/companion/config/src/calibration.cpp
               ${PERCH_SOURCE_DIR}/companion/config/src/pad.cpp
               ${PERCH_SOURCE_DIR}/companion/config/src/mount.cpp)

function(perch_loader_fuzz name id)
  add_executable(${name} loader_fuzz.cpp ${ARGN})
  target_compile_definitions(${name} PRIVATE PERCH_FUZZ_LOADER=${id}
    PERCH_COMPANION_DATA_DIR="${PERCH_SOURCE_DIR}/companion/config/data")
  target_include_directories(${name} PRIVATE
    ${PERCH_SOURCE_DIR}/companion/util/include ${PERCH_SOURCE_DIR}/companion/config/include
    ${PERCH_SOURCE_DIR}/companion/mission/include)
  target_include_directories(${name} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(${name} PRIVATE yaml-cpp ${OpenCV_LIBS} Eigen3::Eigen
                        nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
endfunction()

perch_loader_fuzz(calibration_fuzz 1 ${util_src} ${config_src})
perch_loader_fuzz(pad_fuzz 2 ${util_src} ${config_src})
perch_loader_fuzz(mount_fuzz 3 ${util_src} ${config_src})
perch_loader_fuzz(mission_fuzz 4 ${util_src} ${config_src}
                  ${PERCH_SOURCE_DIR}/companion/mission/src/mission_yaml.cpp
                  ${PERCH_SOURCE_DIR}/companion/mission/src/intents.cpp)
perch_loader_fuzz(mission_log_fuzz 5 ${PERCH_SOURCE_DIR}/companion/mission/src/durable_log.cpp)

add_executable(image_folder_fuzz image_folder_fuzz.cpp
               ${PERCH_SOURCE_DIR}/companion/camera/src/camera_io_module.cpp)
target_include_directories(image_folder_fuzz PRIVATE ${PERCH_SOURCE_DIR}/companion/camera/include
  ${PERCH_SOURCE_DIR}/companion/camera/src ${PERCH_SOURCE_DIR}/companion/config/include
  ${PERCH_SOURCE_DIR}/common/geometry/include ${PERCH_SOURCE_DIR}/companion/util/include)
target_include_directories(image_folder_fuzz SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(image_folder_fuzz PRIVATE ${OpenCV_LIBS} Eigen3::Eigen)
target_compile_options(image_folder_fuzz PRIVATE ${fuzz_flags})
target_link_options(image_folder_fuzz PRIVATE ${fuzz_flags})
