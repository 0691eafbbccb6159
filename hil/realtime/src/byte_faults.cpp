// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/byte_faults.hpp"

#include <algorithm>

namespace perch::hil {

ByteFaultLink::ByteFaultLink(const ByteFaultConfig& cfg, uint64_t seed, uint64_t stream)
    : cfg_(cfg), rng_(seed, stream) {}

void ByteFaultLink::push(const uint8_t* data, size_t n, uint64_t now_us) {
  for (size_t i = 0; i < n; ++i) {
    ++stats_.bytes_in;
    if (cfg_.drop_rate > 0 && rng_.uniform() < cfg_.drop_rate) {
      ++stats_.dropped;
      continue;
    }
    uint8_t byte = data[i];
    if (cfg_.corrupt_rate > 0 && rng_.uniform() < cfg_.corrupt_rate) {
      byte ^= static_cast<uint8_t>(1u << (rng_.next_u64() % 8));
      ++stats_.corrupted;
    }
    uint64_t release = now_us;
    if (cfg_.delay_rate > 0 && rng_.uniform() < cfg_.delay_rate) {
      release += cfg_.delay_us;
      ++stats_.stalls;
    }
    last_release_us_ = std::max(last_release_us_, release);
    queue_.emplace_back(last_release_us_, byte);
  }
}

void ByteFaultLink::pop_due(uint64_t now_us, std::vector<uint8_t>& out) {
  while (!queue_.empty() && queue_.front().first <= now_us) {
    out.push_back(queue_.front().second);
    queue_.pop_front();
    ++stats_.bytes_out;
  }
}

}  // namespace perch::hil
