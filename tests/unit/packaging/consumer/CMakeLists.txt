# SPDX-License-Identifier: BSD-3-Clause
# An integrator's project: finds the installed firmware library with
# find_package(perch_fw) and links perch::firmware (cmake/check-install.sh).
cmake_minimum_required(VERSION 3.16)
project(perch_fw_consumer LANGUAGES CXX)
find_package(perch_fw 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE perch::firmware)
