// SPDX-License-Identifier: BSD-3-Clause
// Ring buffer of the vehicle's inertial/navigation samples, one per filter
// tick, so that an observation captured up to `capacity` ticks ago can be
// fused with the attitude, velocity and displacement of its own capture time.
//
// The buffer (NavHistory) works on storage it is handed; NavHistoryStorage<N>
// owns N slots. So the code is compiled once, whatever the capacity.
#pragma once

#include <cstddef>
#include <cstdint>

#include "perch/fw/vec.hpp"

namespace perch::fw {

struct NavSlot {
  uint64_t time_us = 0;
  Quatf q_body_to_ned;
  Vec2f vel_ne_mps;              // vehicle horizontal velocity (navigation filter)
  Vec2f displacement_ne_m;       // running integral of vel_ne_mps (trapezoid), any origin
  float pos_d_m = 0.0f;          // vehicle down position
  float body_rate_radps = 0.0f;  // |gyro|, 0 when the host gives none
};

class NavHistory {
 public:
  NavHistory(NavSlot* storage, size_t capacity)
      : slots_(storage), capacity_(capacity), newest_(storage) {}
  NavHistory(const NavHistory&) = delete;
  NavHistory& operator=(const NavHistory&) = delete;

  size_t size() const { return size_; }
  size_t capacity() const { return capacity_; }
  bool empty() const { return size_ == 0; }
  void clear() {
    size_ = 0;
    head_ = 0;
    tail_ = 0;
    newest_ = slots_;
  }

  // i = 0 is the oldest sample, size() - 1 the newest.
  const NavSlot& at(size_t i) const {
    size_t k = head_ + i;
    if (k >= capacity_) k -= capacity_;
    return slots_[k];
  }
  const NavSlot& oldest() const { return slots_[head_]; }
  // Not empty() only.
  const NavSlot& newest() const { return *newest_; }

  // Appends, overwriting the oldest sample when full.
  void push(const NavSlot& s) { push_slot() = s; }
  // Appends a slot and returns it to be filled (the oldest when full).
  NavSlot& push_slot() {
    NavSlot& s = slots_[tail_];
    newest_ = &s;
    if (++tail_ == capacity_) tail_ = 0;
    if (size_ < capacity_) {
      ++size_;
    } else {
      head_ = tail_;
    }
    return s;
  }

  // The navigation state at time_us, linearly interpolated between the two
  // samples around it (attitude by normalised lerp). False when time_us is
  // outside [oldest, newest].
  bool sample_at(uint64_t time_us, NavSlot* out) const;

 private:
  NavSlot* slots_;
  size_t capacity_;
  const NavSlot* newest_;
  size_t head_ = 0;  // oldest sample
  size_t tail_ = 0;  // next slot to write
  size_t size_ = 0;
};

template <size_t Capacity>
class NavHistoryStorage {
  static_assert(Capacity >= 2, "the history needs at least two samples to interpolate");
  static_assert(Capacity <= 4096, "a history this long is almost certainly a configuration error");

 protected:
  NavSlot nav_slots_[Capacity];
};

}  // namespace perch::fw
