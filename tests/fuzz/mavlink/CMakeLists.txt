# SPDX-License-Identifier: BSD-3-Clause
# libFuzzer targets for the MAVLink parser (signed and unsigned) and for
# perch-mav's JSON codec (fuzz preset, clang). The sources are compiled into
# the targets so that they carry the coverage and sanitizer instrumentation.
if(NOT PERCH_FUZZ)
  return()
endif()

set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
               -fno-omit-frame-pointer)
set(mavlink_runtime
    ${PERCH_SOURCE_DIR}/mavlink_defs/src/parser.cpp
    ${PERCH_SOURCE_DIR}/mavlink_defs/src/encoder.cpp
    ${PERCH_SOURCE_DIR}/mavlink_defs/src/sha256.cpp
    ${PERCH_SOURCE_DIR}/mavlink_defs/src/signing.cpp)

add_executable(mavlink_parser_fuzz parser_fuzz.cpp ${mavlink_runtime})
add_dependencies(mavlink_parser_fuzz perch_mavlink_generate)
target_include_directories(mavlink_parser_fuzz PRIVATE
  $<TARGET_PROPERTY:perch_mavlink,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_options(mavlink_parser_fuzz PRIVATE ${fuzz_flags})
target_link_options(mavlink_parser_fuzz PRIVATE ${fuzz_flags})
perch_target_warnings(mavlink_parser_fuzz)

find_package(nlohmann_json REQUIRED)
add_executable(mavlink_json_fuzz json_fuzz.cpp ${mavlink_runtime}
               ${PERCH_SOURCE_DIR}/mavlink_defs/tools/json_codec.cpp)
add_dependencies(mavlink_json_fuzz perch_mavlink_generate)
target_include_directories(mavlink_json_fuzz PRIVATE
  $<TARGET_PROPERTY:perch_mavlink,INTERFACE_INCLUDE_DIRECTORIES>
  ${PERCH_SOURCE_DIR}/mavlink_defs/tools)
target_link_libraries(mavlink_json_fuzz PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(mavlink_json_fuzz PRIVATE ${fuzz_flags})
target_link_options(mavlink_json_fuzz PRIVATE ${fuzz_flags})
perch_target_warnings(mavlink_json_fuzz)
