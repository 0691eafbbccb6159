# SPDX-License-Identifier: BSD-3-Clause
# perch::util: errors as values (header-only, no dependencies) and the one
# YAML reader every loader uses (perch::util_yaml, on yaml-cpp). Host-side
# only: the firmware never links it.
find_package(yaml-cpp REQUIRED)

add_library(perch_util INTERFACE)
add_library(perch::util ALIAS perch_util)
target_include_directories(perch_util INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_library(perch_util_yaml src/yaml_reader.cpp)
add_library(perch::util_yaml ALIAS perch_util_yaml)
target_include_directories(perch_util_yaml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perch_util_yaml PUBLIC perch::util yaml-cpp)
perch_target_warnings(perch_util_yaml)
