# SPDX-License-Identifier: BSD-3-Clause
# Benchmarks of the firmware library (not tests; run by hand, see firmware/README.md).
find_package(benchmark REQUIRED)

add_executable(firmware_bench bench_precland.cpp)
target_link_libraries(firmware_bench PRIVATE perch::firmware benchmark::benchmark)
perch_target_warnings(firmware_bench)

add_executable(firmware_callgrind_driver callgrind_driver.cpp)
target_link_libraries(firmware_callgrind_driver PRIVATE perch::firmware)
perch_target_warnings(firmware_callgrind_driver)
