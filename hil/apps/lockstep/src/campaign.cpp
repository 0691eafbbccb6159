// SPDX-License-Identifier: BSD-3-Clause
#include "perch/hil/campaign.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

namespace perch::hil {

Percentiles percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    const double x = q * static_cast<double>(v.size() - 1);
    const size_t i = static_cast<size_t>(std::floor(x));
    const size_t j = std::min(i + 1, v.size() - 1);
    return v[i] + (v[j] - v[i]) * (x - static_cast<double>(i));
  };
  p.p50 = at(0.5);
  p.p95 = at(0.95);
  p.max = v.back();
  return p;
}

CampaignSummary summarize(const std::string& scenario, const std::string& estimator,
                          const std::vector<RunResult>& runs) {
  CampaignSummary s;
  s.scenario = scenario;
  s.estimator = estimator;
  s.runs = static_cast<uint32_t>(runs.size());
  std::vector<double> err, yaw, ttl;
  double rmse_sq = 0;
  int rmse_n = 0;
  for (const RunResult& r : runs) {
    s.sim_time_s += r.sim_time_s;
    ++s.final_states[r.final_target_state];
    if (!r.landed) continue;
    ++s.landed;
    s.precision += r.precision ? 1 : 0;
    err.push_back(r.landing_error_m);
    yaw.push_back(std::abs(r.yaw_error_deg));
    ttl.push_back(r.time_to_land_s);
    s.within_5cm += r.landing_error_m <= 0.05;
    s.within_10cm += r.landing_error_m <= 0.10;
    s.within_15cm += r.landing_error_m <= 0.15;
    if (std::isfinite(r.est_rmse_m)) {
      rmse_sq += r.est_rmse_m * r.est_rmse_m;
      ++rmse_n;
    }
  }
  s.landing_error_m = percentiles(err);
  s.yaw_error_deg = percentiles(yaw);
  s.time_to_land_s = percentiles(ttl);
  s.est_rmse_m = rmse_n ? std::sqrt(rmse_sq / rmse_n) : 0.0;
  return s;
}

std::string to_json(const CampaignSummary& s, double wall_s, unsigned jobs) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["estimator"] = s.estimator;
  j["runs"] = s.runs;
  j["landed"] = s.landed;
  j["precision_landings"] = s.precision;
  j["landing_error_m"] = {{"p50", s.landing_error_m.p50},
                          {"p95", s.landing_error_m.p95},
                          {"max", s.landing_error_m.max}};
  j["within_m"] = {{"0.05", s.within_5cm}, {"0.10", s.within_10cm}, {"0.15", s.within_15cm}};
  j["yaw_error_deg"] = {
      {"p50", s.yaw_error_deg.p50}, {"p95", s.yaw_error_deg.p95}, {"max", s.yaw_error_deg.max}};
  j["est_rmse_m"] = s.est_rmse_m;
  j["time_to_land_s"] = {{"p50", s.time_to_land_s.p50}, {"p95", s.time_to_land_s.p95}};
  j["final_states"] = s.final_states;
  j["sim_time_s"] = s.sim_time_s;
  j["wall_time_s"] = wall_s;
  j["jobs"] = jobs;
  j["real_time_factor"] = wall_s > 0 ? s.sim_time_s / wall_s : 0.0;
  return j.dump(2) + "\n";
}

std::string to_table(const CampaignSummary& s) {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "scenario %-20s estimator %-10s\n"
                "  landed          %u / %u (precision %u)\n"
                "  landing error   p50 %.3f m  p95 %.3f m  max %.3f m\n"
                "  within          5 cm %u  10 cm %u  15 cm %u\n"
                "  |yaw error|     p50 %.2f deg  p95 %.2f deg\n"
                "  estimate RMSE   %.3f m\n"
                "  time to land    p50 %.1f s\n",
                s.scenario.c_str(), s.estimator.c_str(), s.landed, s.runs, s.precision,
                s.landing_error_m.p50, s.landing_error_m.p95, s.landing_error_m.max, s.within_5cm,
                s.within_10cm, s.within_15cm, s.yaw_error_deg.p50, s.yaw_error_deg.p95,
                s.est_rmse_m, s.time_to_land_s.p50);
  std::string t = buf;
  t += "  final states   ";
  for (const auto& [state, n] : s.final_states)
    t += " " + state + " " + std::to_string(n);
  return t + "\n";
}

std::string runs_csv(const std::vector<RunResult>& results) {
  std::ostringstream f;
  f << "run,seed,landed,precision,landing_error_m,error_n_m,error_e_m,yaw_error_deg,"
       "time_to_land_s,est_rmse_m,observations,fused,rejected,crc_errors,final_state\n";
  for (const RunResult& r : results)
    f << r.run << ',' << r.seed << ',' << r.landed << ',' << r.precision << ',' << r.landing_error_m
      << ',' << r.landing_error_n_m << ',' << r.landing_error_e_m << ',' << r.yaw_error_deg << ','
      << r.time_to_land_s << ',' << r.est_rmse_m << ',' << r.observations << ',' << r.fused << ','
      << r.rejected << ',' << r.parser_crc_errors << ',' << r.final_target_state << '\n';
  return f.str();
}

std::vector<uint32_t> shard_runs(uint32_t runs, uint32_t index, uint32_t count) {
  std::vector<uint32_t> v;
  if (count == 0 || index >= count) return v;
  for (uint32_t i = index; i < runs; i += count)
    v.push_back(i);
  return v;
}

bool parse_shard(const std::string& text, uint32_t* index, uint32_t* count) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 == text.size()) return false;
  auto number = [](const std::string& t, uint32_t* out) {
    if (t.empty() || t.size() > 6) return false;
    for (const char c : t)
      if (c < '0' || c > '9') return false;
    *out = static_cast<uint32_t>(std::stoul(t));
    return true;
  };
  uint32_t i = 0, n = 0;
  if (!number(text.substr(0, slash), &i) || !number(text.substr(slash + 1), &n)) return false;
  if (n == 0 || n > 100000 || i >= n) return false;
  *index = i;
  *count = n;
  return true;
}

uint64_t fnv1a64(const std::string& bytes) {
  uint64_t h = 1469598103934665603ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

namespace {

using nlohmann::ordered_json;

// NaN (a run whose estimate was never valid) has no JSON number: null.
ordered_json number(double v) {
  return std::isnan(v) ? ordered_json(nullptr) : ordered_json(v);
}

}  // namespace

std::string to_shard_json(const ShardManifest& m, const std::vector<RunResult>& results) {
  ordered_json j;
  j["scenario"] = m.scenario;
  j["estimator"] = m.estimator;
  j["camera"] = m.camera;
  j["seed"] = m.seed;
  j["runs"] = m.runs;
  j["scenario_hash"] = m.scenario_hash;
  j["shard"] = {m.shard_index, m.shard_count};
  j["wall_time_s"] = m.wall_s;
  j["jobs"] = m.jobs;
  ordered_json rs = ordered_json::array();
  for (const RunResult& r : results) {
    ordered_json x;
    x["run"] = r.run;
    x["seed"] = r.seed;
    x["landed"] = r.landed;
    x["precision"] = r.precision;
    x["landing_error_m"] = number(r.landing_error_m);
    x["landing_error_n_m"] = number(r.landing_error_n_m);
    x["landing_error_e_m"] = number(r.landing_error_e_m);
    x["yaw_error_deg"] = number(r.yaw_error_deg);
    x["time_to_land_s"] = number(r.time_to_land_s);
    x["est_rmse_m"] = number(r.est_rmse_m);
    x["hold_offset_m"] = number(r.hold_offset_m);
    x["observations"] = r.observations;
    x["fused"] = r.fused;
    x["rejected"] = r.rejected;
    x["crc_errors"] = r.parser_crc_errors;
    x["final_state"] = r.final_target_state;
    x["max_retries"] = r.max_retries;
    x["states_seen"] = r.states_seen;
    x["blackout_ticks"] = r.blackout_ticks;
    x["sim_time_s"] = number(r.sim_time_s);
    x["ticks"] = r.ticks;
    rs.push_back(std::move(x));
  }
  j["results"] = std::move(rs);
  // nlohmann writes doubles in their shortest round-trip form.
  return j.dump(1) + "\n";
}

bool from_shard_json(const std::string& text, ShardManifest* m, std::vector<RunResult>* results,
                     std::string* error) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    *error = "not a JSON object";
    return false;
  }
  std::string where;
  auto get = [&](const nlohmann::json& o, const char* key, auto* out) {
    if (!o.contains(key)) {
      *error = where + "key '" + key + "' missing";
      return false;
    }
    const nlohmann::json& v = o[key];
    using T = std::remove_pointer_t<decltype(out)>;
    if constexpr (std::is_same_v<T, double>) {
      if (v.is_null()) {
        *out = std::numeric_limits<double>::quiet_NaN();
        return true;
      }
      if (!v.is_number()) {
        *error = where + "key '" + key + "' is not a number";
        return false;
      }
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!v.is_string()) {
        *error = where + "key '" + key + "' is not a string";
        return false;
      }
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!v.is_boolean()) {
        *error = where + "key '" + key + "' is not a boolean";
        return false;
      }
    } else {
      if (!v.is_number_unsigned()) {
        *error = where + "key '" + key + "' is not a non-negative integer";
        return false;
      }
    }
    *out = v.get<T>();
    return true;
  };
  uint64_t runs = 0, index = 0, count = 0, jobs = 0;
  if (!get(j, "scenario", &m->scenario) || !get(j, "estimator", &m->estimator) ||
      !get(j, "camera", &m->camera) || !get(j, "seed", &m->seed) || !get(j, "runs", &runs) ||
      !get(j, "scenario_hash", &m->scenario_hash) || !get(j, "wall_time_s", &m->wall_s) ||
      !get(j, "jobs", &jobs)) {
    return false;
  }
  if (!j.contains("shard") || !j["shard"].is_array() || j["shard"].size() != 2 ||
      !j["shard"][0].is_number_unsigned() || !j["shard"][1].is_number_unsigned()) {
    *error = "key 'shard' is not [index, count]";
    return false;
  }
  index = j["shard"][0].get<uint64_t>();
  count = j["shard"][1].get<uint64_t>();
  if (count == 0 || index >= count || runs > UINT32_MAX || count > UINT32_MAX) {
    *error = "key 'shard' out of range";
    return false;
  }
  m->runs = static_cast<uint32_t>(runs);
  m->shard_index = static_cast<uint32_t>(index);
  m->shard_count = static_cast<uint32_t>(count);
  m->jobs = static_cast<unsigned>(jobs);
  if (!j.contains("results") || !j["results"].is_array()) {
    *error = "key 'results' missing or not an array";
    return false;
  }
  results->clear();
  for (size_t k = 0; k < j["results"].size(); ++k) {
    const nlohmann::json& x = j["results"][k];
    where = "results[" + std::to_string(k) + "]: ";
    if (!x.is_object()) {
      *error = where + "not an object";
      return false;
    }
    RunResult r;
    uint64_t run = 0, max_retries = 0, states_seen = 0;
    if (!get(x, "run", &run) || !get(x, "seed", &r.seed) || !get(x, "landed", &r.landed) ||
        !get(x, "precision", &r.precision) || !get(x, "landing_error_m", &r.landing_error_m) ||
        !get(x, "landing_error_n_m", &r.landing_error_n_m) ||
        !get(x, "landing_error_e_m", &r.landing_error_e_m) ||
        !get(x, "yaw_error_deg", &r.yaw_error_deg) ||
        !get(x, "time_to_land_s", &r.time_to_land_s) || !get(x, "est_rmse_m", &r.est_rmse_m) ||
        !get(x, "hold_offset_m", &r.hold_offset_m) || !get(x, "observations", &r.observations) ||
        !get(x, "fused", &r.fused) || !get(x, "rejected", &r.rejected) ||
        !get(x, "crc_errors", &r.parser_crc_errors) ||
        !get(x, "final_state", &r.final_target_state) || !get(x, "max_retries", &max_retries) ||
        !get(x, "states_seen", &states_seen) || !get(x, "blackout_ticks", &r.blackout_ticks) ||
        !get(x, "sim_time_s", &r.sim_time_s) || !get(x, "ticks", &r.ticks)) {
      return false;
    }
    if (run >= m->runs || run % m->shard_count != m->shard_index) {
      *error = where + "run " + std::to_string(run) + " is not in shard " +
               std::to_string(m->shard_index) + "/" + std::to_string(m->shard_count) + " of " +
               std::to_string(m->runs) + " runs";
      return false;
    }
    r.run = static_cast<uint32_t>(run);
    r.max_retries = static_cast<uint32_t>(max_retries);
    r.states_seen = static_cast<uint32_t>(states_seen);
    results->push_back(std::move(r));
  }
  return true;
}

bool merge_shards(const std::vector<ShardManifest>& manifests,
                  const std::vector<std::vector<RunResult>>& results,
                  const std::vector<std::string>& names, ShardManifest* merged,
                  std::vector<RunResult>* merged_results, std::string* error) {
  if (manifests.empty() || manifests.size() != results.size() || manifests.size() != names.size()) {
    *error = "nothing to merge";
    return false;
  }
  const ShardManifest& a = manifests[0];
  *merged = a;
  merged->shard_index = 0;
  merged->shard_count = 1;
  merged->wall_s = 0;
  merged->jobs = 0;
  std::vector<int> owner(a.runs, -1);
  merged_results->assign(a.runs, RunResult{});
  for (size_t k = 0; k < manifests.size(); ++k) {
    const ShardManifest& b = manifests[k];
    const char* differs = b.scenario != a.scenario             ? "scenario"
                          : b.estimator != a.estimator         ? "estimator"
                          : b.camera != a.camera               ? "camera"
                          : b.seed != a.seed                   ? "seed"
                          : b.runs != a.runs                   ? "runs"
                          : b.scenario_hash != a.scenario_hash ? "scenario file (hash)"
                                                               : nullptr;
    if (differs) {
      *error = names[k] + ": " + differs + " differs from " + names[0] + "'s";
      return false;
    }
    merged->wall_s += b.wall_s;
    merged->jobs += b.jobs;
    for (const RunResult& r : results[k]) {
      if (r.run >= a.runs) {
        *error = names[k] + ": run " + std::to_string(r.run) + " out of range";
        return false;
      }
      if (owner[r.run] >= 0) {
        *error = names[k] + ": run " + std::to_string(r.run) + " is also in " +
                 names[static_cast<size_t>(owner[r.run])];
        return false;
      }
      owner[r.run] = static_cast<int>(k);
      (*merged_results)[r.run] = r;
    }
  }
  for (uint32_t i = 0; i < a.runs; ++i) {
    if (owner[i] < 0) {
      *error = "run " + std::to_string(i) + " of " + std::to_string(a.runs) +
               " is in none of the shards";
      return false;
    }
  }
  return true;
}

}  // namespace perch::hil
