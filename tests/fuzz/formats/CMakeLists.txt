# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets for the formats that are not companion YAML loaders
# (fuzz preset, clang): the HIL world and scenario files, perch-modal's CSV
# and JSON inputs, perch-replay's JSON lines and the HIL frame channel
# header. Sources are compiled into each target with the fuzzer's coverage
# and sanitizer instrumentation; libraries without it are only the
# third-party ones. Run by cmake/test-fuzz.sh.
if(NOT PERCH_FUZZ)
  return()
endif()
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
               -fno-omit-frame-pointer)
set(src ${PERCH_SOURCE_DIR})

function(perch_format_fuzz name id)
  add_executable(${name} formats_fuzz.cpp ${ARGN})
  target_compile_definitions(${name} PRIVATE PERCH_FUZZ_FORMAT=${id}
    PERCH_COMPANION_DATA_DIR="${PERCH_SOURCE_DIR}/companion/config/data")
  target_include_directories(${name} PRIVATE
    ${src}/companion/util/include ${src}/companion/config/include ${src}/common/geometry/include
    ${src}/companion/camera/include ${src}/companion/mission/include ${src}/companion/modal/include
    ${src}/hil/mission/include ${src}/hil/scenarios/include ${src}/hil/render/include
    ${src}/firmware/include ${src}/firmware/tools)
  target_include_directories(${name} SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(${name} PRIVATE yaml-cpp ${OpenCV_LIBS} Eigen3::Eigen
                        nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
endfunction()

perch_format_fuzz(world_fuzz 1 ${src}/hil/mission/src/world_config.cpp
                  ${src}/hil/scenarios/src/scenario.cpp ${src}/hil/scenarios/src/scenario_yaml.cpp
                  ${src}/companion/util/src/yaml_reader.cpp ${src}/companion/config/src/pad.cpp
                  ${src}/companion/config/src/calibration.cpp ${src}/companion/config/src/mount.cpp)
perch_format_fuzz(scenario_fuzz 2 ${src}/hil/scenarios/src/scenario.cpp
                  ${src}/hil/scenarios/src/scenario_yaml.cpp
                  ${src}/companion/util/src/yaml_reader.cpp)
perch_format_fuzz(modal_fuzz 3 ${src}/companion/modal/src/record.cpp
                  ${src}/companion/modal/src/positions.cpp
                  ${src}/companion/modal/src/mission_log.cpp
                  ${src}/companion/modal/src/planner.cpp
                  ${src}/companion/modal/src/beam_theory.cpp)
set(fw_src)
foreach(f params nav_history measurement estimator pid descent acquisition lost_policy controller
          precland)
  list(APPEND fw_src ${src}/firmware/src/${f}.cpp)
endforeach()
perch_format_fuzz(replay_fuzz 4 ${src}/firmware/tools/replay_core.cpp
                  ${src}/firmware/tools/replay_json.cpp ${fw_src})
perch_format_fuzz(frames_fuzz 5 ${src}/companion/camera/src/frame_channel.cpp)
