# SPDX-License-Identifier: BSD-3-Clause
# Modal identification by Frequency Domain Decomposition (issue 7): library perch_modal and
# the program perch-modal, with its plotting script copied next to the program.
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core)
find_package(nlohmann_json REQUIRED)

add_library(perch_modal
  src/adaptive.cpp
  src/analysis.cpp
  src/beam_theory.cpp
  src/fdd.cpp
  src/mission_log.cpp
  src/planner.cpp
  src/positions.cpp
  src/record.cpp
  src/report.cpp
  src/stitch.cpp
  src/welch.cpp)
target_include_directories(perch_modal PUBLIC include)
target_include_directories(perch_modal SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(perch_modal PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json perch::util
                      PRIVATE ${OpenCV_LIBS})
perch_target_warnings(perch_modal)

add_executable(perch-modal apps/perch_modal.cpp apps/plan_command.cpp)
target_link_libraries(perch-modal PRIVATE perch_modal)
perch_target_warnings(perch-modal)

# The plotting script is copied at build time, so an edit reaches build/bin on the next build.
set(plot_script ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/perch-modal-plot.py)
add_custom_command(OUTPUT ${plot_script}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_modal.py ${plot_script}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/plot_modal.py
  COMMENT "Copying perch-modal-plot.py")
add_custom_target(perch-modal-plot DEPENDS ${plot_script})
add_dependencies(perch-modal perch-modal-plot)
