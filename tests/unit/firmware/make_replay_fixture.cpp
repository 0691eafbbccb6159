// SPDX-License-Identifier: BSD-3-Clause
// perch-fw-make-fixture: writes the committed replay fixture
// (firmware/tools/fixtures/flight_3s.jsonl) from a synthetic flight, with one
// observation of each kind the estimator must handle: a missing capture time,
// a 1 m outlier, a stale frame, one from the future, and angles + distance.
#include <cmath>
#include <cstdio>

#include "replay_json.hpp"
#include "synthetic.hpp"

int main() {
  using perch::fw::replay::Record;
  perch::fw::test::SyntheticConfig sim;
  sim.duration_s = 3.0;
  sim.seed = 21;
  const auto flight = perch::fw::test::make_flight(sim);
  int n_obs = 0;
  for (const auto& t : flight) {
    Record nav;
    nav.kind = Record::Kind::kNav;
    nav.nav = t.nav;
    std::printf("%s\n", perch::fw::replay::record_to_json(nav).c_str());
    for (const auto& o : t.arrivals) {
      Record r;
      r.kind = Record::Kind::kTarget;
      r.obs = o;
      ++n_obs;
      if (n_obs == 20) r.obs.has_capture = false;                   // lag fallback
      if (n_obs == 30) r.obs.pos_body_m.x += 1.0f;                  // outlier
      if (n_obs == 40) r.obs.capture_us = r.obs.arrival_us + 5000;  // from the future
      if (n_obs == 60) {                                            // angles + distance
        const perch::fw::Vec3f p = r.obs.pos_body_m;
        r.obs.has_position = false;
        r.obs.angle_x_rad = std::atan2(p.y, p.z);
        r.obs.angle_y_rad = std::atan2(-p.x, p.z);
        r.obs.distance_m = perch::fw::norm(p);
      }
      std::printf("%s\n", perch::fw::replay::record_to_json(r).c_str());
      if (n_obs == 50) {  // a copy delayed past PLND_MAX_LAT_S: stale
        r.obs.capture_us = r.obs.arrival_us - 210000;
        std::printf("%s\n", perch::fw::replay::record_to_json(r).c_str());
      }
    }
  }
  return 0;
}
