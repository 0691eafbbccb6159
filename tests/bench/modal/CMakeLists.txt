# SPDX-License-Identifier: BSD-3-Clause
# Runtime of the modal analysis on 10-minute records (issue 7). Run:
#   build/bin/perch_modal_bench
find_package(benchmark REQUIRED)
add_executable(perch_modal_bench modal_bench.cpp)
target_link_libraries(perch_modal_bench PRIVATE perch_modal perch_structure benchmark::benchmark)
perch_target_warnings(perch_modal_bench)

# Adaptive layout vs fixed layouts on the harder structures (issue 18). Run:
#   build/bin/perch_layout_bench --seeds 20
add_executable(perch_layout_bench layout_bench.cpp)
target_link_libraries(perch_layout_bench PRIVATE perch_structure_survey)
perch_target_warnings(perch_layout_bench)
