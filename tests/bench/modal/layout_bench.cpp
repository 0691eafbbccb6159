// SPDX-License-Identifier: BSD-3-Clause
// Adaptive layout vs fixed layouts on the harder structures (issue 18), over many seeds.
//
//   build/bin/perch_layout_bench [--seeds N] [--first-seed S] [--structure ss|two-span|both]
//                                [--record-s T]
//   PERCH_LAYOUT_VERBOSE=1: every adaptive decision's reason on stderr.
//
// Structures: the 4 m simply supported beam and the 4 m beam continuous over a support at
// midspan (two spans), both with 7 pads at L/8..7L/8, 3 target modes, 2 sensors (one per UAV),
// always planned with the simply supported prior. Layouts, each over the same seeds (the same
// landing and registration draws per pad):
//   adaptive  the first setup from the prior, every later one chosen from the FDD so far
//             (structure::Survey::decide, the decision the HIL's layout station makes);
//   sweep     a fixed sweep of the same length, the staying sensor at midspan (pad 4);
//   planned   the planner's layout from the prior, fixed (the best fixed layout offline when
//             the prior is right);
//   oracle    the planner's layout from the true structure's modes (the best fixed layout
//             found offline knowing the structure).
// Landings: true = nominal + U(-5, 5) cm; registration: true + N(0, 1 cm). Per layout: setups,
// relocations (pads newly occupied after the first setup), mission time and battery of the
// fleet from the mission model below, and per mode the smallest MAC and largest entry error
// of the stitched shape against the simulated beam's mode at the true positions (unit max
// magnitude, sign aligned), the largest frequency error, and how many seeds left the mode
// undetermined or unidentified (those are left out of MAC and error).
//
// Mission model (hil/MISSIONS.md, beam-one-uav p50): a hop to the next pad 0.456 m away takes
// 11 s from leaving to touchdown and 2 % battery; a longer hop adds its extra distance at the
// transit speed, 1 m/s, at the same 0.18 %/s. Moves between two setups fly in parallel (the
// slowest counts), each setup records record_s (600 s). Mission time = setups x record_s +
// the relocation flights; battery = the fleet's % over all relocations.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "perch/modal/adaptive.hpp"
#include "perch/structure/survey.hpp"

namespace pm = perch::modal;
namespace ps = perch::structure;

namespace {

constexpr double kHopS = 11.0, kHopM = 0.456, kTransitMps = 1.0, kHopPct = 2.0;
constexpr double kPctPerS = kHopPct / kHopS;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Structure {
  std::string name;
  ps::BeamProperties beam;
  int basis = 12;
};

struct Score {
  int setups = 0, relocations = 0;
  double time_s = 0, battery_pct = 0;
  std::vector<double> mac, error, freq_pct;  // per mode; NaN when not identified
  std::vector<bool> ok;
  bool fallback = false;
};

ps::SurveyConfig config(const Structure& s, double record_s, std::uint64_t seed) {
  ps::SurveyConfig c;
  c.beam = s.beam;
  c.basis_size = s.basis;
  for (int i = 1; i <= 7; ++i)
    c.nominal_pos_m.push_back(s.beam.length_m * i / 8.0);
  c.target_modes = {1, 2, 3};
  c.sim.duration_s = record_s;
  c.analysis.welch.segment_length = 8192;
  c.seed = seed;
  return c;
}

void place(ps::Survey& survey, const std::vector<int>& pads, std::uint64_t seed) {
  for (int pad : pads) {
    // One draw per (seed, pad): every layout sees the same landing and registration there.
    std::mt19937_64 rng(seed * 1000033ULL + static_cast<std::uint64_t>(pad));
    std::uniform_real_distribution<double> landing(-0.05, 0.05);
    std::normal_distribution<double> registration(0.0, 0.01);
    const double truth = survey.config().nominal_pos_m[static_cast<size_t>(pad - 1)] + landing(rng);
    survey.set_position(pad, truth, truth + registration(rng));
  }
}

double hop_s(double d_m) {
  return kHopS + std::max(0.0, d_m - kHopM) / kTransitMps;
}

// Moves from one setup to the next: the pads newly occupied, flown from the pads left.
void account_moves(const std::vector<int>& from, const std::vector<int>& to,
                   const std::vector<double>& pos, Score* s) {
  std::vector<int> left, arrive;
  for (int p : from)
    if (std::find(to.begin(), to.end(), p) == to.end()) left.push_back(p);
  for (int p : to)
    if (std::find(from.begin(), from.end(), p) == from.end()) arrive.push_back(p);
  double slowest = 0.0;
  for (size_t i = 0; i < arrive.size(); ++i) {
    const int src = i < left.size() ? left[i] : arrive[i];
    const double t = hop_s(
        std::abs(pos[static_cast<size_t>(arrive[i] - 1)] - pos[static_cast<size_t>(src - 1)]));
    slowest = std::max(slowest, t);
    s->battery_pct += t * kPctPerS;
    ++s->relocations;
  }
  s->time_s += slowest;
}

void score_shapes(const ps::Survey& survey, Score* s) {
  const size_t n_modes = survey.config().target_modes.size();
  s->mac.assign(n_modes, kNaN);
  s->error.assign(n_modes, kNaN);
  s->freq_pct.assign(n_modes, kNaN);
  s->ok.assign(n_modes, false);
  const pm::Result<pm::ModalAnalysis> a = survey.analyse();
  if (!a.ok()) return;
  for (size_t k = 0; k < n_modes && k < a.value().modes.size(); ++k) {
    const pm::ModeEstimate& m = a.value().modes[k];
    s->freq_pct[k] =
        100.0 * std::abs(m.freq_hz / survey.true_frequency_hz(static_cast<int>(k)) - 1.0);
    if (!m.comparison.determined) continue;
    const std::vector<int>& locs = m.stitched.locations;
    Eigen::VectorXd x(static_cast<Eigen::Index>(locs.size())), t(x.size());
    for (size_t i = 0; i < locs.size(); ++i) {
      x(static_cast<Eigen::Index>(i)) = m.stitched.shape(static_cast<Eigen::Index>(i));
      t(static_cast<Eigen::Index>(i)) =
          survey.true_shape(static_cast<int>(k), survey.true_pos_m().at(locs[i]));
    }
    x /= x.cwiseAbs().maxCoeff();
    t /= t.cwiseAbs().maxCoeff();
    if (x.dot(t) < 0) t = -t;
    s->mac[k] = std::pow(x.dot(t), 2) / (x.squaredNorm() * t.squaredNorm());
    s->error[k] = (x - t).cwiseAbs().maxCoeff();
    s->ok[k] = true;
  }
}

Score run_fixed(const Structure& st, const std::vector<std::vector<int>>& setups, double record_s,
                std::uint64_t seed) {
  ps::Survey survey(config(st, record_s, seed));
  Score s;
  for (size_t k = 0; k < setups.size(); ++k) {
    place(survey, setups[k], seed);
    if (!survey.measure(setups[k]).ok()) std::abort();
    s.time_s += record_s;
    if (k > 0) account_moves(setups[k - 1], setups[k], survey.config().nominal_pos_m, &s);
  }
  s.setups = static_cast<int>(setups.size());
  score_shapes(survey, &s);
  return s;
}

Score run_adaptive(const Structure& st, double record_s, std::uint64_t seed,
                   std::vector<std::vector<int>>* layout) {
  ps::Survey survey(config(st, record_s, seed));
  std::map<std::string, int> at = {{"uav1", 0}, {"uav2", 0}};
  Score s;
  std::vector<int> last;
  for (;;) {
    const pm::Result<pm::LayoutDecision> d = survey.decide(at);
    if (!d.ok()) {
      std::fprintf(stderr, "seed %llu: %s\n", static_cast<unsigned long long>(seed),
                   d.error().c_str());
      break;
    }
    if (std::getenv("PERCH_LAYOUT_VERBOSE") != nullptr)
      std::fprintf(stderr, "seed %llu: %s\n", static_cast<unsigned long long>(seed),
                   d.value().reason.c_str());
    if (d.value().finished) break;
    s.fallback = s.fallback || d.value().fallback;
    for (const pm::VehicleOrder& o : d.value().orders) {
      if (o.action == pm::VehicleOrder::Action::kMove) at[o.vehicle] = o.to_pad;
      if (o.action == pm::VehicleOrder::Action::kFinish) at.erase(o.vehicle);
    }
    const std::vector<int>& pads = d.value().pads;
    place(survey, pads, seed);
    if (!survey.measure(pads).ok()) std::abort();
    s.time_s += record_s;
    if (!last.empty()) account_moves(last, pads, survey.config().nominal_pos_m, &s);
    last = pads;
    layout->push_back(pads);
  }
  s.setups = static_cast<int>(survey.setups().size());
  score_shapes(survey, &s);
  return s;
}

std::vector<std::vector<int>> planned(const Structure& st, bool oracle) {
  ps::Survey survey(config(st, 600.0, 1));
  pm::PlanRequest r;
  r.pads = {1, 2, 3, 4, 5, 6, 7};
  r.pos_m = survey.config().nominal_pos_m;
  r.modes = {1, 2, 3};
  r.sensors = 2;
  pm::BeamTheory prior;
  prior.length_m = st.beam.length_m;
  r.prior = pm::beam_prior(prior, r.pos_m, r.modes);
  if (oracle) {
    for (Eigen::Index i = 0; i < r.prior.rows(); ++i)
      for (Eigen::Index m = 0; m < r.prior.cols(); ++m)
        r.prior(i, m) = survey.true_shape(static_cast<int>(m), r.pos_m[static_cast<size_t>(i)]);
  }
  const pm::Result<pm::LayoutPlan> p = pm::plan_layout(r);
  std::vector<std::vector<int>> out;
  if (!p.ok()) {
    std::fprintf(stderr, "%s plan: %s\n", oracle ? "oracle" : "prior", p.error().c_str());
    return out;
  }
  for (const pm::PlannedSetup& s : p.value().setups)
    out.push_back(s.pads);
  return out;
}

std::string layout_text(const std::vector<std::vector<int>>& setups) {
  std::string t;
  for (size_t k = 0; k < setups.size(); ++k) {
    t += k ? "/" : "";
    for (size_t i = 0; i < setups[k].size(); ++i)
      t += (i ? "," : "") + std::to_string(setups[k][i]);
  }
  return t;
}

void table(const std::string& structure, const std::string& name, const std::string& layout,
           const std::vector<Score>& runs) {
  const size_t modes = runs.front().mac.size();
  double setups = 0, reloc = 0, time = 0, batt = 0;
  int fallbacks = 0;
  for (const Score& s : runs) {
    setups += s.setups;
    reloc += s.relocations;
    time += s.time_s;
    batt += s.battery_pct;
    fallbacks += s.fallback ? 1 : 0;
  }
  const double n = static_cast<double>(runs.size());
  std::string mac, err, freq, lost;
  char buf[64];
  for (size_t k = 0; k < modes; ++k) {
    double mn = 1.0, mx = 0.0, fmax = 0.0;
    int missing = 0;
    for (const Score& s : runs) {
      if (!std::isnan(s.freq_pct[k])) fmax = std::max(fmax, s.freq_pct[k]);
      if (!s.ok[k]) {
        ++missing;
        continue;
      }
      mn = std::min(mn, s.mac[k]);
      mx = std::max(mx, s.error[k]);
    }
    const char* sep = k ? ", " : "";
    std::snprintf(buf, sizeof buf, "%s%.4f", sep,
                  missing == static_cast<int>(runs.size()) ? kNaN : mn);
    mac += buf;
    std::snprintf(buf, sizeof buf, "%s%.3f", sep,
                  missing == static_cast<int>(runs.size()) ? kNaN : mx);
    err += buf;
    std::snprintf(buf, sizeof buf, "%s%.2f", sep, fmax);
    freq += buf;
    std::snprintf(buf, sizeof buf, "%s%d", sep, missing);
    lost += buf;
  }
  std::printf("| %s | %s `%s` | %.1f / %.1f | %.0f s | %.1f %% | %s | %s | %s | %s |%s\n",
              structure.c_str(), name.c_str(), layout.c_str(), setups / n, reloc / n, time / n,
              batt / n, lost.c_str(), mac.c_str(), err.c_str(), freq.c_str(),
              fallbacks ? (" fallback on " + std::to_string(fallbacks) + " seeds").c_str() : "");
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 20;
  std::uint64_t first = 1;
  double record_s = 600.0;
  std::string which = "both";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--seeds") {
      seeds = std::atoi(v.c_str());
    } else if (a == "--first-seed") {
      first = std::strtoull(v.c_str(), nullptr, 10);
    } else if (a == "--structure") {
      which = v;
    } else if (a == "--record-s") {
      record_s = std::atof(v.c_str());
    } else {
      std::fprintf(stderr,
                   "usage: %s [--seeds N] [--first-seed S] [--structure ss|two-span|both] "
                   "[--record-s T]\n",
                   argv[0]);
      return 2;
    }
  }
  if (seeds < 1 || record_s < 60) {
    std::fprintf(stderr, "--seeds >= 1, --record-s >= 60\n");
    return 2;
  }
  std::vector<Structure> structures;
  Structure ss{"4 m simply supported", {}, 12};
  ss.beam.length_m = 4.0;
  Structure two{"4 m two-span (support at 2 m), simply supported prior", {}, 40};
  two.beam.length_m = 4.0;
  two.beam.support_pos_m = {2.0};
  if (which == "ss" || which == "both") structures.push_back(ss);
  if (which == "two-span" || which == "both") structures.push_back(two);
  if (structures.empty()) return 2;

  std::printf("%d seeds from %llu, %.0f s per setup, 2 sensors, modes 1-3, 7 pads at L/8..7L/8\n",
              seeds, static_cast<unsigned long long>(first), record_s);
  std::printf(
      "| structure | layout | setups / relocations | mission time | battery | "
      "undetermined or missing per mode | MAC min per mode | max shape error per mode | "
      "frequency error max, %% |\n|---|---|---|---|---|---|---|---|---|\n");
  for (const Structure& st : structures) {
    std::vector<Score> adaptive, sweep, plan, oracle;
    std::map<std::string, int> adaptive_layouts;
    const std::vector<std::vector<int>> sweep_layout = {{4, 1}, {4, 2}, {4, 3},
                                                        {4, 5}, {4, 6}, {4, 7}};
    const auto plan_layout = planned(st, false);
    const auto oracle_layout = planned(st, true);
    for (int k = 0; k < seeds; ++k) {
      const std::uint64_t seed = first + static_cast<std::uint64_t>(k);
      std::vector<std::vector<int>> chosen;
      adaptive.push_back(run_adaptive(st, record_s, seed, &chosen));
      ++adaptive_layouts[layout_text(chosen)];
      sweep.push_back(run_fixed(st, sweep_layout, record_s, seed));
      if (!plan_layout.empty()) plan.push_back(run_fixed(st, plan_layout, record_s, seed));
      if (!oracle_layout.empty()) oracle.push_back(run_fixed(st, oracle_layout, record_s, seed));
    }
    std::string chosen;
    for (const auto& [l, count] : adaptive_layouts)
      chosen += (chosen.empty() ? "" : "; ") + l + " x" + std::to_string(count);
    table(st.name, "adaptive", chosen, adaptive);
    table(st.name, "fixed sweep", layout_text(sweep_layout), sweep);
    if (!plan.empty()) table(st.name, "planned from the prior", layout_text(plan_layout), plan);
    if (!oracle.empty())
      table(st.name, "best offline (true modes)", layout_text(oracle_layout), oracle);
    std::fflush(stdout);
  }
  return 0;
}
