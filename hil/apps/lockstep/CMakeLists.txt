# SPDX-License-Identifier: BSD-3-Clause
add_library(perch_hil_lockstep STATIC
  src/closed_loop.cpp
  src/scenario_setup.cpp
  src/synthetic_camera.cpp)
add_library(perch::hil_lockstep ALIAS perch_hil_lockstep)
target_include_directories(perch_hil_lockstep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(perch_hil_lockstep PUBLIC perch::sim perch::fc perch::hil_scenario
                      perch::companion_config perch::geometry)
perch_target_warnings(perch_hil_lockstep)

# The landing run hosts the firmware library, when it is in the tree.
if(TARGET perch::firmware)  # hil/fc builds perch::fc_precland then
  find_package(nlohmann_json 3 REQUIRED)
  add_library(perch_hil_landing STATIC src/landing_run.cpp src/campaign.cpp
              src/scenario_params.cpp src/landing_sequence.cpp)
  add_library(perch::hil_landing ALIAS perch_hil_landing)
  target_link_libraries(perch_hil_landing PUBLIC perch::hil_lockstep perch::fc_hosted_precland
                        PRIVATE perch::companion_landing_target nlohmann_json::nlohmann_json)
  perch_target_warnings(perch_hil_landing)
endif()

# The rendered vision source: perch::render + the companion's pipeline core.
if(TARGET perch::firmware AND EXISTS ${PERCH_SOURCE_DIR}/hil/render/CMakeLists.txt
   AND EXISTS ${PERCH_SOURCE_DIR}/companion/vision/CMakeLists.txt)
  add_library(perch_hil_vision STATIC src/vision_camera.cpp)
  add_library(perch::hil_vision ALIAS perch_hil_vision)
  target_link_libraries(perch_hil_vision PUBLIC perch::hil_landing
                        PRIVATE perch::render perch::companion_vision perch::companion_config)
  perch_target_warnings(perch_hil_vision)
  set(PERCH_HIL_VISION ON PARENT_SCOPE)
endif()
