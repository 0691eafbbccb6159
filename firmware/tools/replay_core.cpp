// SPDX-License-Identifier: BSD-3-Clause
#include "replay_core.hpp"

namespace perch::fw::replay {
namespace {

class Writer {
 public:
  Writer(char* buf, size_t size) : buf_(buf), size_(size) {}
  void put(char c) {
    if (len_ + 1 < size_) {
      buf_[len_++] = c;
    } else {
      overflow_ = true;
    }
  }
  void str(const char* s) {
    while (*s != '\0')
      put(*s++);
  }
  void uint(uint64_t v) {
    char tmp[24];
    int n = 0;
    do {
      tmp[n++] = static_cast<char>('0' + v % 10);
      v /= 10;
    } while (v != 0);
    while (n > 0)
      put(tmp[--n]);
  }
  // Fixed point, six decimals, via double (exact for any float below 2^33).
  void num(float f) {
    if (!(f == f) || f > 1e12f || f < -1e12f) {
      str("null");
      return;
    }
    double d = static_cast<double>(f);
    if (d < 0) {
      d = -d;
      if (d * 1e6 >= 0.5) put('-');
    }
    const uint64_t micro = static_cast<uint64_t>(d * 1e6 + 0.5);
    uint(micro / 1000000u);
    put('.');
    uint64_t frac = micro % 1000000u;
    for (uint64_t div = 100000u; div > 0; div /= 10) {
      put(static_cast<char>('0' + frac / div));
      frac %= div;
    }
  }
  void boolean(bool b) { str(b ? "true" : "false"); }
  void pair(const float v[2]) {
    put('[');
    num(v[0]);
    put(',');
    num(v[1]);
    put(']');
  }
  size_t finish() {
    if (overflow_ || size_ == 0) return 0;
    buf_[len_] = '\0';
    return len_;
  }

 private:
  char* buf_;
  size_t size_;
  size_t len_ = 0;
  bool overflow_ = false;
};

}  // namespace

Record from_flat(const FlatRecord& f) {
  Record r;
  const float* v = f.v;
  if (f.kind == 0) {
    r.kind = Record::Kind::kNav;
    r.nav.time_us = f.t_us;
    r.nav.q_body_to_ned = {v[0], v[1], v[2], v[3]};
    r.nav.vel_ned_mps = {v[4], v[5], v[6]};
    r.nav.pos_ned_m = {v[7], v[8], v[9]};
    r.nav.has_gyro = (f.flags & kFlagGyro) != 0;
    r.nav.gyro_body_radps = {v[10], v[11], v[12]};
  } else {
    r.kind = Record::Kind::kTarget;
    r.obs.arrival_us = f.t_us;
    r.obs.has_capture = (f.flags & kFlagCapture) != 0;
    r.obs.capture_us = f.capture_us;
    r.obs.has_position = (f.flags & kFlagPosition) != 0;
    r.obs.pos_body_m = {v[0], v[1], v[2]};
    r.obs.has_orientation = (f.flags & kFlagOrientation) != 0;
    r.obs.q_pad_to_body = {v[3], v[4], v[5], v[6]};
    r.obs.angle_x_rad = v[7];
    r.obs.angle_y_rad = v[8];
    r.obs.distance_m = v[9];
  }
  return r;
}

FlatRecord to_flat(const Record& r) {
  FlatRecord f{};
  float* v = f.v;
  if (r.kind == Record::Kind::kNav) {
    const NavSample& n = r.nav;
    f.kind = 0;
    f.t_us = n.time_us;
    f.flags = n.has_gyro ? kFlagGyro : 0;
    const float src[13] = {n.q_body_to_ned.w,  n.q_body_to_ned.x,   n.q_body_to_ned.y,
                           n.q_body_to_ned.z,  n.vel_ned_mps.x,     n.vel_ned_mps.y,
                           n.vel_ned_mps.z,    n.pos_ned_m.x,       n.pos_ned_m.y,
                           n.pos_ned_m.z,      n.gyro_body_radps.x, n.gyro_body_radps.y,
                           n.gyro_body_radps.z};
    for (int i = 0; i < 13; ++i)
      v[i] = src[i];
  } else {
    const Observation& o = r.obs;
    f.kind = 1;
    f.t_us = o.arrival_us;
    f.capture_us = o.capture_us;
    f.flags = static_cast<uint8_t>((o.has_capture ? kFlagCapture : 0) |
                                   (o.has_orientation ? kFlagOrientation : 0) |
                                   (o.has_position ? kFlagPosition : 0));
    const float src[10] = {
        o.pos_body_m.x,    o.pos_body_m.y,    o.pos_body_m.z, o.q_pad_to_body.w, o.q_pad_to_body.x,
        o.q_pad_to_body.y, o.q_pad_to_body.z, o.angle_x_rad,  o.angle_y_rad,     o.distance_m};
    for (int i = 0; i < 10; ++i)
      v[i] = src[i];
  }
  return f;
}

const char* to_string(FeedError e) {
  switch (e) {
    case FeedError::kOk:
      return "ok";
    case FeedError::kTargetBeforeNav:
      return "target record before the first nav record";
    case FeedError::kTooManyTargets:
      return "more than 8 target records in one tick";
  }
  return "?";
}

Line Replayer::step() {
  ObserveResult results[kMaxTargetsPerTick];
  const PrecLandOutput& out = pl_.step(nav_, obs_, n_obs_, results);
  Line l;
  l.t_us = nav_.time_us;
  l.valid = out.estimate.valid;
  l.pos_rel_ne_m[0] = out.estimate.pos_rel_ne_m.x;
  l.pos_rel_ne_m[1] = out.estimate.pos_rel_ne_m.y;
  l.vel_rel_ne_mps[0] = out.estimate.vel_rel_ne_mps.x;
  l.vel_rel_ne_mps[1] = out.estimate.vel_rel_ne_mps.y;
  l.nis[0] = pl_.health().last_innovation[0].nis;
  l.nis[1] = pl_.health().last_innovation[1].nis;
  l.fused = out.n_fused > 0;
  l.rejected = out.last_reject;
  l.state = out.setpoints.state;
  l.vel_sp_ne_mps[0] = out.setpoints.vel_ne_mps.x;
  l.vel_sp_ne_mps[1] = out.setpoints.vel_ne_mps.y;
  l.vel_sp_d_mps = out.setpoints.vel_d_mps;
  n_obs_ = 0;
  return l;
}

FeedError Replayer::feed(const Record& r, bool* completed, Line* line) {
  *completed = false;
  if (r.kind == Record::Kind::kTarget) {
    if (!has_nav_) return FeedError::kTargetBeforeNav;
    if (n_obs_ == kMaxTargetsPerTick) return FeedError::kTooManyTargets;
    obs_[n_obs_++] = r.obs;
    return FeedError::kOk;
  }
  if (has_nav_) {
    *line = step();
    *completed = true;
  }
  nav_ = r.nav;
  has_nav_ = true;
  return FeedError::kOk;
}

bool Replayer::finish(Line* line) {
  if (!has_nav_) return false;
  *line = step();
  has_nav_ = false;
  return true;
}

size_t format_line(const Line& l, bool with_setpoints, char* buf, size_t size) {
  Writer w(buf, size);
  w.str("{\"t_us\":");
  w.uint(l.t_us);
  w.str(",\"valid\":");
  w.boolean(l.valid);
  w.str(",\"pos_rel_ned_m\":");
  w.pair(l.pos_rel_ne_m);
  w.str(",\"vel_rel_ned_mps\":");
  w.pair(l.vel_rel_ne_mps);
  w.str(",\"nis\":");
  w.pair(l.nis);
  w.str(",\"fused\":");
  w.boolean(l.fused);
  w.str(",\"rejected\":");
  if (l.rejected == RejectReason::kNone) {
    w.str("null");
  } else {
    w.put('"');
    w.str(to_string(l.rejected));
    w.put('"');
  }
  if (with_setpoints) {
    w.str(",\"state\":\"");
    w.str(to_string(l.state));
    w.str("\",\"vel_sp_ned_mps\":");
    w.pair(l.vel_sp_ne_mps);
    w.str(",\"vel_sp_d_mps\":");
    w.num(l.vel_sp_d_mps);
  }
  w.str("}\n");
  return w.finish();
}

}  // namespace perch::fw::replay
