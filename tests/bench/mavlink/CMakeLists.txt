# SPDX-License-Identifier: BSD-3-Clause
find_package(benchmark REQUIRED)

add_executable(mavlink_bench mavlink_bench.cpp)
target_link_libraries(mavlink_bench PRIVATE perch::mavlink benchmark::benchmark)
perch_target_warnings(mavlink_bench)

# Instruction counting under callgrind (tests/bench/mavlink/instructions_per_byte.sh).
add_executable(mavlink_callgrind_parse callgrind_parse.cpp)
target_link_libraries(mavlink_callgrind_parse PRIVATE perch::mavlink)
perch_target_warnings(mavlink_callgrind_parse)
