// SPDX-License-Identifier: BSD-3-Clause
// Step responses of the flight-controller core on both presets, written as
// CSV for the plots in hil/fc/README.md (run by hand; see the README).
//
//   perch-hil-step-responses OUT_DIR
//
// Files: OUT_DIR/<vehicle>_<test>.csv with time_s,target,response columns.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "perch/fc/tuning.hpp"
#include "perch/hil/closed_loop.hpp"
#include "perch/sim/presets.hpp"

using namespace perch;

namespace {

struct Metrics {
  double rise_s = NAN, overshoot = 0, settle_s = NAN;
};

Metrics metrics(const std::vector<double>& t, const std::vector<double>& y, double t0, double y0,
                double step) {
  Metrics m;
  double t10 = NAN, t90 = NAN;
  double peak = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const double f = (y[i] - y0) / step;
    if (t[i] < t0) continue;
    if (std::isnan(t10) && f >= 0.1) t10 = t[i];
    if (std::isnan(t90) && f >= 0.9) t90 = t[i];
    peak = std::max(peak, f);
  }
  m.rise_s = t90 - t10;
  m.overshoot = std::max(0.0, peak - 1.0);
  for (size_t i = t.size(); i-- > 0;) {
    if (std::abs((y[i] - y0) / step - 1.0) > 0.05) {
      m.settle_s = t[i] - t0;
      break;
    }
  }
  return m;
}

hil::ClosedLoop hovering(const sim::Airframe& a, const fc::FcParams& p) {
  sim::SimConfig c;
  c.airframe = a;
  c.seed = 3;
  c.initial = sim::Vehicle::resting(a, c.terrain, 0, 0, 0);
  hil::ClosedLoop loop(c, p);
  loop.fc().set_mode(fc::Mode::guided);
  loop.fc().arm();
  loop.fc().takeoff(5.0);
  loop.run_for(12.0);
  return loop;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : ".";
  struct V {
    const char* name;
    sim::Airframe a;
    fc::FcParams p;
  };
  for (const V& v : {V{"x8", sim::preset_x8(), fc::params_x8()},
                     V{"qav210", sim::preset_qav210(), fc::params_qav210()}}) {
    // Roll-angle step of 10° in STABILIZE at hover throttle.
    {
      hil::ClosedLoop loop = hovering(v.a, v.p);
      const double thr = loop.fc().status().thr_hover;
      loop.fc().set_mode(fc::Mode::stabilize);
      fc::PilotInput pilot;
      pilot.throttle = thr;
      loop.fc().set_pilot(pilot);
      loop.run_for(0.5);
      std::vector<double> t, y;
      std::ofstream f(out + "/" + v.name + "_roll_step.csv");
      f << "time_s,target_deg,roll_deg,rate_target_dps,rate_dps\n";
      const double t0 = loop.time_s() + 0.2;
      const double step_deg = 10.0;
      while (loop.time_s() < t0 + 1.5) {
        if (loop.time_s() >= t0) {
          pilot.roll = step_deg / 30.0;
          loop.fc().set_pilot(pilot);
        }
        loop.step();
        const Eigen::Vector3d rpy =
            sim::euler_rpy_rad(loop.sim().truth().body.q_ned_body) * 180 / M_PI;
        t.push_back(loop.time_s());
        y.push_back(rpy.x());
        f << loop.time_s() - t0 << ',' << (loop.time_s() >= t0 ? step_deg : 0) << ',' << rpy.x()
          << ',' << loop.fc().status().rate_target_body_radps.x() * 180 / M_PI << ','
          << loop.sim().truth().body.rate_body_radps.x() * 180 / M_PI << '\n';
      }
      const Metrics m = metrics(t, y, t0, 0.0, step_deg);
      std::printf("%-7s roll 10deg   rise %.3f s  overshoot %4.1f %%  settle(5%%) %.3f s\n", v.name,
                  m.rise_s, 100 * m.overshoot, m.settle_s);
    }
    // Horizontal position step of 2 m north and altitude step of 1 m in GUIDED.
    for (int axis : {0, 2}) {
      hil::ClosedLoop loop = hovering(v.a, v.p);
      const Eigen::Vector3d start = loop.fc().last_input().pos_ned_m;
      const double step = axis == 0 ? 2.0 : -1.0;
      Eigen::Vector3d target = start;
      target[axis] += step;
      const double t0 = loop.time_s();
      loop.fc().set_guided_position(target, std::nullopt);
      std::vector<double> t, y;
      std::ofstream f(out + "/" + v.name + (axis == 0 ? "_north_step.csv" : "_alt_step.csv"));
      f << "time_s,target_m,nav_m,truth_m\n";
      const double nav_truth_offset =
          loop.fc().last_input().pos_ned_m[axis] - loop.sim().truth().body.pos_ned_m[axis];
      while (loop.time_s() < t0 + 8.0) {
        loop.step();
        const double nav = loop.fc().last_input().pos_ned_m[axis];
        t.push_back(loop.time_s());
        y.push_back(nav);
        f << loop.time_s() - t0 << ',' << target[axis] - start[axis] << ',' << nav - start[axis]
          << ',' << loop.sim().truth().body.pos_ned_m[axis] + nav_truth_offset - start[axis]
          << '\n';
      }
      const Metrics m = metrics(t, y, t0, start[axis], step);
      std::printf("%-7s %-12s rise %.3f s  overshoot %4.1f %%  settle(5%%) %.3f s\n", v.name,
                  axis == 0 ? "north 2 m" : "climb 1 m", m.rise_s, 100 * m.overshoot, m.settle_s);
    }
  }
  // Hover accuracy in wind: 60 s at 5 m, truth error against the target with
  // the navigation error removed (what the controller can know about).
  std::printf("\nhover at 5 m for 60 s (horizontal error, nav error removed)\n");
  for (const V& v : {V{"x8", sim::preset_x8(), fc::params_x8()},
                     V{"qav210", sim::preset_qav210(), fc::params_qav210()}}) {
    for (const double wind : {0.0, 5.4}) {
      sim::SimConfig c;
      c.airframe = v.a;
      c.seed = 9;
      c.wind.mean_mps = wind;
      c.wind.gust_mps = wind > 0 ? 6.7 : 0.0;
      c.wind.direction_deg = 270;
      c.initial = sim::Vehicle::resting(v.a, c.terrain, 0, 0, 0);
      hil::ClosedLoop loop(c, v.p);
      loop.fc().set_mode(fc::Mode::guided);
      loop.fc().arm();
      loop.fc().takeoff(5.0);
      loop.run_for(15.0);
      double sq = 0, worst = 0;
      int n = 0;
      std::ofstream f(out + "/" + v.name + (wind > 0 ? "_hover_wind.csv" : "_hover_calm.csv"));
      f << "time_s,err_n_m,err_e_m,wind_n_mps,wind_e_mps\n";
      while (loop.time_s() < 75.0) {
        loop.step();
        const Eigen::Vector3d e = loop.sim().truth().body.pos_ned_m +
                                  loop.sim().nav().pos_error_ned_m() -
                                  loop.fc().status().pos_target_ned_m;
        sq += e.head<2>().squaredNorm();
        worst = std::max(worst, e.head<2>().norm());
        ++n;
        f << loop.time_s() << ',' << e.x() << ',' << e.y() << ','
          << loop.sim().truth().wind_ned_mps.x() << ',' << loop.sim().truth().wind_ned_mps.y()
          << '\n';
      }
      std::printf("%-7s wind %.1f gust %.1f m/s: rms %.3f m, max %.3f m\n", v.name, wind,
                  c.wind.gust_mps, std::sqrt(sq / n), worst);
    }
  }
  return 0;
}
