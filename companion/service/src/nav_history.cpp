// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/nav_history.hpp"

#include <algorithm>
#include <cstdlib>
#include <type_traits>
#include <utility>

namespace perch::companion {

namespace {

// The two samples around t (or the one nearest it at either end), with the
// interpolation weight of the later one.
template <class Sample>
std::optional<std::pair<const Sample*, const Sample*>> bracket(const std::deque<Sample>& s,
                                                               int64_t t, int64_t max_gap_us,
                                                               double* weight) {
  if (s.empty()) return std::nullopt;
  auto after = s.begin();
  while (after != s.end() && after->fc_time_us < t)
    ++after;
  const Sample* a = nullptr;
  const Sample* b = nullptr;
  if (after == s.begin()) {
    a = b = &*after;
  } else if (after == s.end()) {
    a = b = &s.back();
  } else {
    a = &*(after - 1);
    b = &*after;
  }
  const int64_t gap = std::min(std::llabs(a->fc_time_us - t), std::llabs(b->fc_time_us - t));
  if (gap > max_gap_us) return std::nullopt;
  const int64_t span = b->fc_time_us - a->fc_time_us;
  *weight = span > 0 ? static_cast<double>(t - a->fc_time_us) / static_cast<double>(span) : 0.0;
  return std::make_pair(a, b);
}

}  // namespace

void NavHistory::on_frame(const mav::Frame& frame) {
  mav::visit(frame, [&](const auto& msg) {
    using M = std::decay_t<decltype(msg)>;
    if constexpr (std::is_same_v<M, mav::LocalPositionNed>) {
      const int64_t t = static_cast<int64_t>(msg.time_boot_ms) * 1000;
      if (!positions_.empty() && t < positions_.back().fc_time_us) positions_.clear();  // FC reboot
      positions_.push_back({t, Eigen::Vector3d(msg.x, msg.y, msg.z)});
      if (positions_.size() > capacity_) positions_.pop_front();
      ++positions_in_;
    } else if constexpr (std::is_same_v<M, mav::Attitude> ||
                         std::is_same_v<M, mav::AttitudeQuaternion>) {
      Eigen::Quaterniond q;
      if constexpr (std::is_same_v<M, mav::Attitude>) {
        q = Eigen::AngleAxisd(msg.yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(msg.pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(msg.roll, Eigen::Vector3d::UnitX());
      } else {
        q = Eigen::Quaterniond(msg.q1, msg.q2, msg.q3, msg.q4).normalized();
      }
      const int64_t t = static_cast<int64_t>(msg.time_boot_ms) * 1000;
      if (!attitudes_.empty() && t < attitudes_.back().fc_time_us) attitudes_.clear();
      attitudes_.push_back({t, q});
      if (attitudes_.size() > capacity_) attitudes_.pop_front();
      ++attitudes_in_;
    }
  });
}

std::optional<NavState> NavHistory::at(int64_t fc_time_us, int64_t max_gap_us) const {
  double wp = 0.0;
  double wq = 0.0;
  const auto p = bracket(positions_, fc_time_us, max_gap_us, &wp);
  const auto q = bracket(attitudes_, fc_time_us, max_gap_us, &wq);
  if (!p || !q) return std::nullopt;
  NavState s;
  s.fc_time_us = std::max(p->second->fc_time_us, q->second->fc_time_us);
  s.pos_ned_m = (1.0 - wp) * p->first->ned_m + wp * p->second->ned_m;
  s.world_from_body = q->first->q.slerp(wq, q->second->q).normalized();
  return s;
}

std::optional<Eigen::Quaterniond> NavHistory::attitude_at(int64_t fc_time_us,
                                                          int64_t max_gap_us) const {
  double w = 0.0;
  const auto q = bracket(attitudes_, fc_time_us, max_gap_us, &w);
  if (!q) return std::nullopt;
  return q->first->q.slerp(w, q->second->q).normalized();
}

std::optional<NavState> NavHistory::newest() const {
  if (positions_.empty() || attitudes_.empty()) return std::nullopt;
  NavState s;
  s.fc_time_us = std::max(positions_.back().fc_time_us, attitudes_.back().fc_time_us);
  s.pos_ned_m = positions_.back().ned_m;
  s.world_from_body = attitudes_.back().q;
  return s;
}

}  // namespace perch::companion
