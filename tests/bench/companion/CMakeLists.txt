# SPDX-License-Identifier: BSD-3-Clause
# Companion and renderer benchmarks (Google Benchmark) and the pose
# accuracy campaign. Run from the source dir:
#   build/bin/bench_companion_vision
#   build/bin/bench_render
#   build/bin/bench_vision_accuracy
find_package(benchmark REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(APRILTAG REQUIRED IMPORTED_TARGET apriltag)

add_executable(bench_companion_vision bench_vision.cpp)
target_include_directories(bench_companion_vision PRIVATE ${PERCH_SOURCE_DIR}/tests/unit/companion)
target_include_directories(bench_companion_vision SYSTEM PRIVATE /usr/include/apriltag)
target_link_libraries(bench_companion_vision PRIVATE perch::companion_link perch::companion_vision perch::render
                      PkgConfig::APRILTAG benchmark::benchmark)
perch_target_warnings(bench_companion_vision)

add_executable(bench_render bench_render.cpp)
target_include_directories(bench_render PRIVATE ${PERCH_SOURCE_DIR}/tests/unit/companion)
target_link_libraries(bench_render PRIVATE perch::render perch::companion_vision benchmark::benchmark)
perch_target_warnings(bench_render)

add_executable(bench_vision_accuracy vision_accuracy.cpp)
target_include_directories(bench_vision_accuracy PRIVATE ${PERCH_SOURCE_DIR}/tests/unit/companion)
target_link_libraries(bench_vision_accuracy PRIVATE perch::companion_vision perch::render)
perch_target_warnings(bench_vision_accuracy)

# Accuracy through a camera imaging chain (tone curve, blur, noise, JPEG):
#   build/bin/bench_vision_chain [frames_per_height] [seed] [profiles]
find_package(OpenCV REQUIRED COMPONENTS imgcodecs)
add_executable(bench_vision_chain vision_chain.cpp)
target_include_directories(bench_vision_chain PRIVATE ${PERCH_SOURCE_DIR}/tests/unit/companion)
target_link_libraries(bench_vision_chain PRIVATE perch::companion_vision perch::render
                      opencv_imgcodecs)
perch_target_warnings(bench_vision_chain)

# False tags over clutter frames: build/bin/bench_vision_clutter [frames] [seed]
add_executable(bench_vision_clutter vision_clutter.cpp)
target_include_directories(bench_vision_clutter PRIVATE ${PERCH_SOURCE_DIR}/tests/unit/companion)
target_link_libraries(bench_vision_clutter PRIVATE perch::companion_vision perch::render
                      opencv_imgcodecs)
perch_target_warnings(bench_vision_clutter)

# Instructions per frame by difference, on the host (callgrind) and on arm64
# (qemu-user with qemu_insn_count.c): tests/bench/companion/insns_per_frame.sh
add_executable(vision_insns vision_insns.cpp)
target_include_directories(vision_insns PRIVATE ${PERCH_SOURCE_DIR}/tests/unit/companion)
target_link_libraries(vision_insns PRIVATE perch::companion_link perch::companion_vision
                      perch::render)
perch_target_warnings(vision_insns)

# Renderer and pose-solver output, hashed, for before/after identity checks
# of a refactoring: build/bin/identity_hashes > before.txt (identity_hashes.cpp).
add_executable(identity_hashes identity_hashes.cpp)
target_include_directories(identity_hashes PRIVATE ${PERCH_SOURCE_DIR}/tests/unit/companion)
target_link_libraries(identity_hashes PRIVATE perch::companion_vision perch::render)
perch_target_warnings(identity_hashes)

# Why far tags are missed: build/bin/vision_far_diag [frames_per_height] [seed] [profile]
add_executable(vision_far_diag vision_far_diag.cpp)
target_include_directories(vision_far_diag PRIVATE ${PERCH_SOURCE_DIR}/tests/unit/companion)
target_include_directories(vision_far_diag SYSTEM PRIVATE /usr/include/apriltag)
target_link_libraries(vision_far_diag PRIVATE perch::companion_vision perch::render
                      PkgConfig::APRILTAG opencv_imgcodecs)
perch_target_warnings(vision_far_diag)
