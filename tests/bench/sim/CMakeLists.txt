# SPDX-License-Identifier: BSD-3-Clause
# Step-response and hover-in-wind drivers (run by hand; hil/fc/README.md).
add_executable(perch-hil-step-responses step_responses.cpp)
target_link_libraries(perch-hil-step-responses PRIVATE perch::hil_lockstep)
perch_target_warnings(perch-hil-step-responses)

# Every field of loaded scenarios, for before/after checks of the loader:
#   build/bin/scenario_dump hil/scenarios/*.yaml tests/fuzz/formats/corpus/scenario/*
add_executable(scenario_dump scenario_dump.cpp)
target_link_libraries(scenario_dump PRIVATE perch::hil_scenario)
perch_target_warnings(scenario_dump)
