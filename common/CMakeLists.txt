# SPDX-License-Identifier: BSD-3-Clause
# What onboard code and the simulator both need, and nothing else
# (DESIGN.md, Layout), in dependency order.
perch_add_components(. geometry)
