// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/clock.hpp"

#include <sys/resource.h>
#include <time.h>

#include <cerrno>

namespace perch::hil {

void sleep_until_mono_us(int64_t t_us) {
  // A negative time would give a negative tv_nsec (EINVAL): it is past.
  if (t_us <= 0) return;
  const timespec ts{static_cast<time_t>(t_us / 1000000),
                    static_cast<long>((t_us % 1000000) * 1000)};
  // Only EINTR is retried: absolute time, so the retry ends at the same
  // instant; any other error (none are expected) must not spin forever.
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

double cpu_self_s() {
  rusage ru{};
  ::getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

}  // namespace perch::hil
