# SPDX-License-Identifier: BSD-3-Clause
# The onboard service, one library per folder (each with its README), in
# dependency order: errors and the one YAML reader (util), configuration
# files, the vision pipeline, camera sources,
# the MAVLink link, the mission state machine, the companion service that
# joins them, modal analysis, and the programs.
perch_add_components(. util config vision camera link mission service modal apps)
