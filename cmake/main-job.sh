#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# The README's main job: one precision landing in real time. perch-hil land
# runs the simulated flight controller (hosting the firmware library at
# 400 Hz) on the master side of a pseudo-terminal and starts the real
# `perch-companion run` on the slave side; the companion sees only rendered
# camera frames (over a UNIX socket) and the MAVLink stream.
set -eu
bin="${PERCH_BIN_DIR:-build/bin}"
exec "$bin/perch-hil" land --scenario hil/scenarios/calm.yaml
