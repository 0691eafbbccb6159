# SPDX-License-Identifier: BSD-3-Clause
perch_add_gtest(mavlink_codec_test
  SOURCES crc_test.cpp roundtrip_test.cpp reference_frames_test.cpp parser_test.cpp
          sha256_test.cpp signed_frames_test.cpp
  LIBS perch::mavlink
  LABELS unit)
target_include_directories(mavlink_codec_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The generator must stop on bad XML naming file, line and problem.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME mavlink_generator_rejects_bad_xml
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/generator_errors_test.py
          ${PERCH_SOURCE_DIR}/mavlink_defs/generator/mavgen.py
          ${CMAKE_CURRENT_SOURCE_DIR}/bad_xml)
set_tests_properties(mavlink_generator_rejects_bad_xml PROPERTIES LABELS unit)

# perch-mav, run as a real program.
perch_add_gtest(perch_mav_test
  SOURCES perch_mav_test.cpp
  LIBS perch::mavlink_json perch::mavlink_keys util
  LABELS unit)
target_include_directories(perch_mav_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(perch_mav_test perch-mav)
# GCC 12 reports -Wnull-dereference inside nlohmann::ordered_map once it is
# inlined here (a false positive in a system header); keep the rest.
target_compile_options(perch_mav_test PRIVATE -Wno-null-dereference)

# The committed reference frames are those the derivation scripts compute.
add_test(NAME mavlink_frames_match_their_derivation
  COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/check_derived_frames.py
          ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(mavlink_frames_match_their_derivation PROPERTIES LABELS unit)
