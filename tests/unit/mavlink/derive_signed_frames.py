#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Derives the signed frames of signed_frames_test.cpp from the MAVLink
signing specification alone, independently of perch's C++ (hashlib's
SHA-256, the bitwise CRC and the payloads of derive_reference_frames.py).

A signed v2 frame is the unsigned frame with incompat flag 0x01 (which the
checksum covers) followed by 13 bytes:
  link_id (1), timestamp (6, little-endian, 10 us units since
  2015-01-01 00:00:00 UTC), signature (6) where
  signature = sha256(secret_key + header + payload + crc + link_id +
                     timestamp)[:6]
and header is the 10 bytes from the STX on. The key is derived from a
passphrase as MAVProxy's "signing setup" does: sha256(passphrase).

Run it to print the byte arrays pasted into the test.
"""
import calendar
import hashlib
import struct

from derive_reference_frames import command_long, crc16_mcrf4xx, heartbeat, landing_target

PASSPHRASE = b"perch signing test"
KEY = hashlib.sha256(PASSPHRASE).digest()
# 2026-12-19 18:00:00 UTC, in 10 us units since 2015-01-01 00:00:00 UTC.
T0 = (calendar.timegm((2026, 12, 19, 18, 0, 0)) - calendar.timegm((2015, 1, 1, 0, 0, 0))) * 100000


def unsigned_v2(seq, sys, comp, msgid, crc_extra, payload, incompat):
    while len(payload) > 1 and payload[-1] == 0:
        payload = payload[:-1]
    header = bytes([0xFD, len(payload), incompat, 0, seq, sys, comp]) + struct.pack("<I", msgid)[:3]
    crc = crc16_mcrf4xx(header[1:] + payload + bytes([crc_extra]))
    return header + payload + struct.pack("<H", crc)


def sign(frame, link_id, timestamp, key=KEY):
    block = bytes([link_id]) + struct.pack("<Q", timestamp)[:6]
    signature = hashlib.sha256(key + frame + block).digest()[:6]
    return frame + block + signature


def signed_v2(seq, sys, comp, msgid, crc_extra, payload, link_id, timestamp):
    return sign(unsigned_v2(seq, sys, comp, msgid, crc_extra, payload, 0x01), link_id, timestamp)


heartbeat_frame = signed_v2(0, 1, 1, 0, 50, heartbeat, 0, T0)
# The heartbeat with custom_mode 4 -> 5 and a checksum recomputed to match,
# the signature left as it was: only the signature can catch it.
forged = bytearray(heartbeat_frame[:-13])
forged[10] = 5
forged = bytes(forged[:-2])
forged += struct.pack("<H", crc16_mcrf4xx(forged[1:] + bytes([50]))) + heartbeat_frame[-13:]

FRAMES = {
    "kSignedHeartbeat": heartbeat_frame,
    "kSignedLandingTarget": signed_v2(42, 1, 191, 149, 200, landing_target, 2, T0 + 100),
    "kSignedCommandLong": signed_v2(5, 255, 190, 76, 152, command_long, 1, T0 + 200),
    "kForgedHeartbeat": forged,
}

if __name__ == "__main__":
    print(f"// key = sha256({PASSPHRASE.decode()!r}) = {KEY.hex()}")
    print(f"constexpr uint64_t kT0 = {T0};")
    for name, frame in FRAMES.items():
        body = ", ".join(f"0x{b:02X}" for b in frame)
        print(f"constexpr uint8_t {name}[] = {{{body}}};")
