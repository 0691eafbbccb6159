#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Derives the reference frames of reference_frames_test.cpp from the
MAVLink specification alone, independently of perch's generator and runtime.

For each frame: the payload is the fields in wire order (sorted by element
size, extensions last), little-endian (struct.pack '<'); v2 drops trailing
zero bytes of the payload (keeping one); the header is
  v2: FD len incompat=0 compat=0 seq sys comp msgid(3 bytes LE)
  v1: FE len seq sys comp msgid
and the checksum is CRC-16/MCRF4XX (poly 0x1021 reflected, init 0xFFFF)
over every byte after the STX, then the message's CRC_EXTRA (published:
HEARTBEAT 50, COMMAND_LONG 152, LANDING_TARGET 200), sent low byte first.

The frames of another length are those a receiver must take as pymavlink
and the C library do (payload shorter than the known fields: zero-filled;
longer: the known fields read, the rest ignored; the checksum over the
payload as sent): a v2 HEARTBEAT with 3 bytes of extensions perch does not
know, v1 frames shorter and longer than the base length, and a v1
LANDING_TARGET carrying its extension fields.
Run it to print the byte arrays pasted into the test.
"""
import struct


def crc16_mcrf4xx(data, crc=0xFFFF):
    # Bitwise form, so that it shares no code with the table-driven C++.
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ 0x8408 if crc & 1 else crc >> 1
    return crc


def v2(seq, sys, comp, msgid, crc_extra, payload):
    while len(payload) > 1 and payload[-1] == 0:
        payload = payload[:-1]
    header = bytes([0xFD, len(payload), 0, 0, seq, sys, comp]) + struct.pack("<I", msgid)[:3]
    crc = crc16_mcrf4xx(header[1:] + payload + bytes([crc_extra]))
    return header + payload + struct.pack("<H", crc)


def v2_untruncated(seq, sys, comp, msgid, crc_extra, payload):
    header = bytes([0xFD, len(payload), 0, 0, seq, sys, comp]) + struct.pack("<I", msgid)[:3]
    crc = crc16_mcrf4xx(header[1:] + payload + bytes([crc_extra]))
    return header + payload + struct.pack("<H", crc)


def v1(seq, sys, comp, msgid, crc_extra, payload):
    header = bytes([0xFE, len(payload), seq, sys, comp, msgid])
    crc = crc16_mcrf4xx(header[1:] + payload + bytes([crc_extra]))
    return header + payload + struct.pack("<H", crc)


# HEARTBEAT: custom_mode=4 (GUIDED), type=2 (QUADROTOR), autopilot=3
# (ARDUPILOTMEGA), base_mode=0x51, system_status=4 (ACTIVE), mavlink_version=3.
heartbeat = struct.pack("<IBBBBB", 4, 2, 3, 0x51, 4, 3)
# COMMAND_LONG arm: param1=1, params 2..7 = 0, command=400, target 1/1,
# confirmation=0 (the trailing zero is truncated on the wire).
command_long = struct.pack("<7fHBBB", 1.0, 0, 0, 0, 0, 0, 0, 400, 1, 1, 0)
# LANDING_TARGET: time_usec=1000000, angle_x=0.25, angle_y=-0.5,
# distance=2, size_x=size_y=0, target_num=0, frame=12 (BODY_FRD); extensions
# x=0.5, y=-0.25, z=2, q=(1,0,0,0), type=2 (VISION_FIDUCIAL), position_valid=1.
landing_target = struct.pack("<Q5fBB3f4fBB", 1000000, 0.25, -0.5, 2.0, 0, 0, 0, 12,
                             0.5, -0.25, 2.0, 1, 0, 0, 0, 2, 1)

FRAMES = {
    "kHeartbeatV2": v2(0, 1, 1, 0, 50, heartbeat),
    "kCommandLongV2": v2(5, 255, 190, 76, 152, command_long),
    "kLandingTargetV2": v2(42, 1, 191, 149, 200, landing_target),
    "kHeartbeatV1": v1(7, 255, 190, 0, 50, heartbeat),
    # Lengths other than the known ones.
    "kHeartbeatV2Long": v2_untruncated(1, 1, 1, 0, 50, heartbeat + bytes([0x11, 0x22, 0x33])),
    "kHeartbeatV1Short": v1(8, 255, 190, 0, 50, heartbeat[:6]),
    "kHeartbeatV1Long": v1(9, 255, 190, 0, 50, heartbeat + bytes([0x44, 0x55])),
    "kLandingTargetV1WithExtensions": v1(10, 1, 191, 149, 200, landing_target),
}

if __name__ == "__main__":
    for name, frame in FRAMES.items():
        body = ", ".join(f"0x{b:02X}" for b in frame)
        print(f"constexpr uint8_t {name}[] = {{{body}}};")
