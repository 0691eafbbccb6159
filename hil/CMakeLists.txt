# SPDX-License-Identifier: BSD-3-Clause
# The HIL harness, in dependency order: the vehicle simulation, the flight
# controller stand-in, scenario files, the camera renderer, the structure
# model, the lockstep landing runs and programs, the real-time pty mode and
# the mission worlds.
perch_add_components(. sim fc scenarios render structure apps realtime mission)
