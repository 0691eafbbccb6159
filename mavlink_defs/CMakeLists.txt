# SPDX-License-Identifier: BSD-3-Clause
# mavlink_defs: the MAVLink contract between companion and flight controller.
#
#   perch::mavlink       framing runtime + generated message headers
#                        (freestanding: also built for Cortex-M)
#   perch::mavlink_json  JSON conversion of payloads (not on Cortex-M)
#   perch-mav            dump / encode command-line tool (not on Cortex-M)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

set(PERCH_MAVLINK_XML
    ${CMAKE_CURRENT_SOURCE_DIR}/xml/enums.xml
    ${CMAKE_CURRENT_SOURCE_DIR}/xml/messages.xml)
set(PERCH_MAVGEN ${CMAKE_CURRENT_SOURCE_DIR}/generator/mavgen.py)
set(PERCH_MAVLINK_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(PERCH_MAVLINK_GENERATED
    ${PERCH_MAVLINK_GEN_DIR}/perch/mavlink/messages.hpp
    ${PERCH_MAVLINK_GEN_DIR}/perch/mavlink/reflection.hpp)

add_custom_command(
  OUTPUT ${PERCH_MAVLINK_GENERATED}
  COMMAND Python3::Interpreter ${PERCH_MAVGEN} --out ${PERCH_MAVLINK_GEN_DIR} ${PERCH_MAVLINK_XML}
  DEPENDS ${PERCH_MAVGEN} ${PERCH_MAVLINK_XML}
  COMMENT "Generating MAVLink codec from XML"
  VERBATIM)
add_custom_target(perch_mavlink_generate DEPENDS ${PERCH_MAVLINK_GENERATED})

add_library(perch_mavlink STATIC src/parser.cpp src/encoder.cpp src/sha256.cpp src/signing.cpp
            ${PERCH_MAVLINK_GENERATED})
add_library(perch::mavlink ALIAS perch_mavlink)
add_dependencies(perch_mavlink perch_mavlink_generate)
target_include_directories(perch_mavlink PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${PERCH_MAVLINK_GEN_DIR})
target_compile_features(perch_mavlink PUBLIC cxx_std_17)
perch_target_warnings(perch_mavlink)
if(PERCH_BARE_METAL)
  target_compile_options(perch_mavlink PRIVATE -fno-exceptions -fno-rtti)
  return()
endif()

# Host only: JSON conversion and perch-mav.
add_subdirectory(tools)
