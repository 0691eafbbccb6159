# SPDX-License-Identifier: BSD-3-Clause
# Install rules and Debian packages (issue 17), in one place: every
# program's, the firmware library's and the data files' destinations, and
# the three packages CPack makes of them.
#
#   perch-companion   perch-companion, perch-mission, the camera I/O module
#                     (lib/perch/perch_camera_io.so), the systemd units,
#                     /etc/perch/companion.yaml, the default calibration,
#                     pad and mount in /usr/share/perch/companion
#   perch-tools       perch-mav, perch-pad, perch-modal (+ its plot script),
#                     perch-replay
#   libperch-fw-dev   <perch/fw/*.hpp>, libperch_firmware.a and the CMake
#                     package perch_fw (find_package(perch_fw))
#
# cmake/package.sh builds the `package` preset (prefix /usr, Debian's
# hardening flags, the data folder compiled in as /usr/share/perch/companion)
# and runs cpack and lintian.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Absolute for a /usr prefix (/etc, /lib/systemd/system, as Debian has
# them), inside the prefix otherwise (a test install into a folder).
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(PERCH_SYSTEMD_UNIT_DIR /lib/systemd/system)
  set(PERCH_CONFIG_DIR /etc/perch)
else()
  set(PERCH_SYSTEMD_UNIT_DIR lib/systemd/system)
  set(PERCH_CONFIG_DIR ${CMAKE_INSTALL_SYSCONFDIR}/perch)
endif()
set(PERCH_DATA_DIR ${CMAKE_INSTALL_DATADIR}/perch)
set(PERCH_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc)

# Programs.
set(companion_programs perch-companion perch-mission)
set(tool_programs perch-mav perch-pad perch-modal perch-replay)
foreach(t ${companion_programs})
  if(TARGET ${t})
    install(TARGETS ${t} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT companion)
  endif()
endforeach()
foreach(t ${tool_programs})
  if(TARGET ${t})
    install(TARGETS ${t} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
  endif()
endforeach()
# The camera I/O module perch-companion loads for a device, a video file or
# an image folder (companion/camera/src/camera_io.hpp), where it looks.
if(TARGET perch_camera_io)
  install(TARGETS perch_camera_io LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/perch
          COMPONENT companion)
endif()
# A manual page per program, written at build time from its --help
# (cmake/manpage.cmake); a cross build runs the program through its emulator.
set(perch_man_summary_perch-companion "precision-landing companion: detect, run, mission, doctor")
set(perch_man_summary_perch-mission "check sensor deployment mission files")
set(perch_man_summary_perch-mav "dump, encode and sign MAVLink frames; make signing keys")
set(perch_man_summary_perch-pad "check and print AprilTag landing pads at true scale")
set(perch_man_summary_perch-modal "modal identification and sensor layout planning from beam records")
set(perch_man_summary_perch-replay "replay a flight log through the precision-landing filter")
set(perch_man_pages)
foreach(t ${companion_programs} ${tool_programs})
  if(NOT TARGET ${t})
    continue()
  endif()
  set(page ${CMAKE_CURRENT_BINARY_DIR}/man/${t}.1.gz)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${t}> -DNAME=${t}
            "-DSUMMARY=${perch_man_summary_${t}}" -DVERSION=${PROJECT_VERSION}
            "-DEMULATOR=${CMAKE_CROSSCOMPILING_EMULATOR}" -DOUT=${page}
            -P ${PERCH_SOURCE_DIR}/cmake/manpage.cmake
    DEPENDS ${t} ${PERCH_SOURCE_DIR}/cmake/manpage.cmake
    COMMENT "manual page ${t}.1" VERBATIM)
  list(APPEND perch_man_pages ${page})
  if(t IN_LIST companion_programs)
    set(component companion)
  else()
    set(component tools)
  endif()
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT ${component})
endforeach()
add_custom_target(perch_man_pages ALL DEPENDS ${perch_man_pages})

# perch-modal calls the plot script next to itself.
install(PROGRAMS ${PERCH_SOURCE_DIR}/companion/modal/scripts/plot_modal.py
        DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME perch-modal-plot.py COMPONENT tools)

# Data, configuration, units.
install(FILES
  ${PERCH_SOURCE_DIR}/companion/config/data/c270_640x480.yaml
  ${PERCH_SOURCE_DIR}/companion/config/data/c270_640x480_ost.yaml
  ${PERCH_SOURCE_DIR}/companion/config/data/pad_default.yaml
  ${PERCH_SOURCE_DIR}/companion/config/data/mount_default.yaml
  DESTINATION ${PERCH_DATA_DIR}/companion COMPONENT companion)
install(FILES companion.yaml DESTINATION ${PERCH_CONFIG_DIR} COMPONENT companion)
install(FILES systemd/perch-companion.service systemd/perch-companion-mission.service
        DESTINATION ${PERCH_SYSTEMD_UNIT_DIR} COMPONENT companion)

# The firmware library and its CMake package.
if(TARGET perch_firmware)
  install(TARGETS perch_firmware ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT fwdev)
  install(DIRECTORY ${PERCH_SOURCE_DIR}/firmware/include/perch
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT fwdev)
  set(PERCH_FW_LIBRARY ${CMAKE_INSTALL_LIBDIR}/libperch_firmware.a)
  set(PERCH_FW_INCLUDE_DIR ${CMAKE_INSTALL_INCLUDEDIR})
  set(fw_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/perch_fw)
  configure_package_config_file(perch_fwConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/perch_fwConfig.cmake
    INSTALL_DESTINATION ${fw_cmake_dir}
    PATH_VARS PERCH_FW_LIBRARY PERCH_FW_INCLUDE_DIR)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/perch_fwConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/perch_fwConfig.cmake
                ${CMAKE_CURRENT_BINARY_DIR}/perch_fwConfigVersion.cmake
          DESTINATION ${fw_cmake_dir} COMPONENT fwdev)
endif()

# Per package: copyright (machine-readable), changelog.gz, README.
string(TIMESTAMP PERCH_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
set(PERCH_PACKAGE_CONTACT "perch maintainers <perch@example.org>" CACHE STRING
    "Maintainer of the Debian packages")
foreach(pkg perch-companion perch-tools libperch-fw-dev)
  set(docdir ${CMAKE_CURRENT_BINARY_DIR}/doc/${pkg})
  configure_file(debian/copyright ${docdir}/copyright COPYONLY)
  configure_file(debian/changelog.in ${docdir}/changelog @ONLY)
  execute_process(COMMAND gzip -9nf ${docdir}/changelog)
endforeach()
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/doc/perch-companion/copyright
              ${CMAKE_CURRENT_BINARY_DIR}/doc/perch-companion/changelog.gz
              ${PERCH_SOURCE_DIR}/README.md
        DESTINATION ${PERCH_DOC_DIR}/perch-companion COMPONENT companion)
install(FILES ${PERCH_SOURCE_DIR}/companion/apps/README.md
        DESTINATION ${PERCH_DOC_DIR}/perch-companion RENAME README.programs.md COMPONENT companion)
install(FILES debian/perch-tools.lintian-overrides DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides
        RENAME perch-tools COMPONENT tools)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/doc/perch-tools/copyright
              ${CMAKE_CURRENT_BINARY_DIR}/doc/perch-tools/changelog.gz
        DESTINATION ${PERCH_DOC_DIR}/perch-tools COMPONENT tools)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/doc/libperch-fw-dev/copyright
              ${CMAKE_CURRENT_BINARY_DIR}/doc/libperch-fw-dev/changelog.gz
              ${PERCH_SOURCE_DIR}/firmware/README.md
        DESTINATION ${PERCH_DOC_DIR}/libperch-fw-dev COMPONENT fwdev)

include(PerchCPack.cmake)
