# SPDX-License-Identifier: BSD-3-Clause
# CPack: three Debian packages from the install components (CMakeLists.txt).
# CPack indents the long descriptions itself: their lines start unindented.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME perch)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "${PERCH_PACKAGE_CONTACT}")
set(CPACK_PACKAGE_VENDOR "the perch authors")
set(CPACK_RESOURCE_FILE_LICENSE ${PERCH_SOURCE_DIR}/LICENSE)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL companion tools fwdev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://doi.org/10.1002/stc.2942")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # Depends from the linked libraries
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)

set(CPACK_DEBIAN_COMPANION_PACKAGE_NAME perch-companion)
set(CPACK_DEBIAN_COMPANION_PACKAGE_SECTION science)
set(CPACK_COMPONENT_COMPANION_DESCRIPTION
"precision landing companion for AprilTag pads (onboard service)
perch-companion runs on the vehicle's onboard Linux computer next to an
ArduPilot-class flight controller. It detects a pad of AprilTags with the
camera, solves the landing point's pose and streams LANDING_TARGET with
TIMESYNC over a serial MAVLink link (run), or flies a sensor-deployment
mission (mission). perch-companion doctor checks camera, calibration,
serial link, flight controller and log space before a flight. Systemd
units read /etc/perch/companion.yaml.")
set(CPACK_DEBIAN_COMPANION_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_LIST_DIR}/debian/conffiles)

set(CPACK_DEBIAN_TOOLS_PACKAGE_NAME perch-tools)
set(CPACK_DEBIAN_TOOLS_PACKAGE_SECTION science)
# perch-modal-plot.py is run by perch-modal; its plots need matplotlib.
set(CPACK_DEBIAN_TOOLS_PACKAGE_DEPENDS "python3")
set(CPACK_DEBIAN_TOOLS_PACKAGE_RECOMMENDS "python3-matplotlib, python3-numpy")
set(CPACK_COMPONENT_TOOLS_DESCRIPTION
"tools for perch precision landing: pads, MAVLink, modal analysis, replay
perch-pad checks a pad layout against a camera and prints it at true scale
(PDF or PNG); perch-mav dumps and encodes MAVLink frames; perch-modal
identifies modes by frequency domain decomposition from sensor records;
perch-replay replays recorded inputs through the firmware library.")

set(CPACK_DEBIAN_FWDEV_PACKAGE_NAME libperch-fw-dev)
set(CPACK_DEBIAN_FWDEV_PACKAGE_SECTION libdevel)
set(CPACK_COMPONENT_FWDEV_DESCRIPTION
"freestanding precision-landing filter library for flight controllers
The perch firmware library: a per-axis Kalman filter of the pad's relative
position fused at each observation's capture time, NIS gating, a descent
cone, yaw alignment and a target-lost policy, with a parameter table in
the style of ArduPilot's PLND_* parameters. No heap, no exceptions, no
RTTI, no I/O. Headers, static library and the CMake package perch_fw.")
include(CPack)
