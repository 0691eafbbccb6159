#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""CPU of `perch-companion run`'s serial loop, without vision.

A pty stands in for the flight controller's UART and a UNIX socket for the
HIL frame channel; the socket accepts the companion and then sends no frame,
so every cycle the program spends is the serial loop's (and the capture
thread's wait). The "FC" side writes a HEARTBEAT once a second (a valid
MAVLink 2 frame, so the companion identifies an FC and runs its link logic)
and reads whatever the companion sends. CPU is utime + stime of the process
from /proc/PID/stat over the measured span.

  tests/hil/realtime/serial_loop_cpu.py build/bin/perch-companion [seconds]

Prints one line: "<binary>: <percent> % of a core over <s> s".
"""
import os
import pty
import select
import socket
import subprocess
import sys
import tempfile
import time


def crc_x25(data, crc=0xFFFF):
    for b in data:
        tmp = b ^ (crc & 0xFF)
        tmp = (tmp ^ (tmp << 4)) & 0xFF
        crc = ((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4)) & 0xFFFF
    return crc


def heartbeat(seq):
    # HEARTBEAT (id 0, CRC_EXTRA 50) from system 1 component 1: quadrotor,
    # ArduPilot, standby; payload in wire order (custom_mode first).
    payload = bytes([0, 0, 0, 0, 2, 3, 1, 3, 3])
    header = bytes([len(payload), 0, 0, seq & 0xFF, 1, 1, 0, 0, 0])
    crc = crc_x25(header + payload + bytes([50]))
    return bytes([0xFD]) + header + payload + bytes([crc & 0xFF, crc >> 8])


def main():
    binary = sys.argv[1]
    seconds = float(sys.argv[2]) if len(sys.argv) > 2 else 10.0
    master, slave = pty.openpty()
    slave_path = os.ttyname(slave)
    tmp = tempfile.mkdtemp()
    sock_path = os.path.join(tmp, "camera.sock")
    server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    server.bind(sock_path)
    server.listen(1)
    proc = subprocess.Popen([binary, "run", "--serial", slave_path, "--camera",
                             "unix:" + sock_path], stderr=subprocess.DEVNULL)
    server.settimeout(10)
    conn, _ = server.accept()
    seq = 0
    next_hb = 0.0

    def pump(until):
        nonlocal seq, next_hb
        while time.monotonic() < until:
            now = time.monotonic()
            if now >= next_hb:
                os.write(master, heartbeat(seq))
                seq += 1
                next_hb = now + 1.0
            r, _, _ = select.select([master], [], [], 0.05)
            if r:
                os.read(master, 4096)

    def cpu_s():
        with open("/proc/%d/stat" % proc.pid) as f:
            fields = f.read().rsplit(")", 1)[1].split()
        return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")

    pump(time.monotonic() + 2.0)  # start-up (pipeline creation, first open)
    c0, t0 = cpu_s(), time.monotonic()
    pump(t0 + seconds)
    c1, t1 = cpu_s(), time.monotonic()
    proc.terminate()
    proc.wait(10)
    conn.close()
    print("%s: %.1f %% of a core over %.0f s" % (binary, 100 * (c1 - c0) / (t1 - t0), t1 - t0))


if __name__ == "__main__":
    main()
