// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The real-time HIL's two clock reads, in one place: the absolute sleep that
// paces the 400 Hz loops and the frame streamer on CLOCK_MONOTONIC, and the
// process CPU time they report. Everything else in hil/ runs on simulated
// time; only the real-time adapters call these.
#include <cstdint>

namespace perch::hil {

/// Sleeps until CLOCK_MONOTONIC reads `t_us` (absolute, microseconds since
/// the clock's epoch, the scale of companion::monotonic_us()). Returns at once
/// when that time has passed (or `t_us` is negative); a signal does not cut
/// the sleep short.
void sleep_until_mono_us(int64_t t_us);

/// CPU time (user + system) this process has used so far, in seconds.
double cpu_self_s();

}  // namespace perch::hil
