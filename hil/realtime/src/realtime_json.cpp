// SPDX-License-Identifier: BSD-3-Clause
#include <nlohmann/json.hpp>

#include "perch/hil/realtime_run.hpp"

namespace perch::hil {
namespace {

nlohmann::json faults_json(const ByteFaultStats& f) {
  return {{"bytes_in", f.bytes_in},
          {"bytes_out", f.bytes_out},
          {"dropped", f.dropped},
          {"corrupted", f.corrupted},
          {"stalls", f.stalls}};
}

double finite_or_zero(double x) {
  return std::isfinite(x) ? x : 0.0;
}

}  // namespace

std::string to_json(const Scenario& s, const RealtimeResult& r) {
  nlohmann::json j;
  j["scenario"] = s.name;
  j["mode"] = "realtime-pty";
  j["runs"] = 1;
  j["landed"] = r.landed ? 1 : 0;
  j["within_tolerance"] = r.within_tolerance;
  j["precision"] = r.precision;
  j["landing_error_m"] = {
      {"p50", r.landing_error_m}, {"p95", r.landing_error_m}, {"max", r.landing_error_m}};
  j["landing_error_ne_m"] = {r.landing_error_n_m, r.landing_error_e_m};
  j["yaw_error_deg"] = {{"p50", std::abs(r.yaw_error_deg)}, {"p95", std::abs(r.yaw_error_deg)}};
  j["est_rmse_m"] = finite_or_zero(r.est_rmse_m);
  j["time_to_land_s"] = {{"p50", r.time_to_land_s}};
  j["final_target_state"] = r.final_target_state;
  j["fc"] = r.fc;
  if (r.fc == "ardupilot")
    j["ardupilot_precland"] = {{"acquisitions", r.ac_acquisitions},
                               {"init_failures", r.ac_init_failures},
                               {"losses", r.ac_losses},
                               {"blind_lands", r.ac_blind_lands}};
  j["landing_targets_in"] = r.landing_targets_in;
  j["fused"] = r.fused;
  j["rejected"] = r.rejected;
  j["fc_parser"] = {{"bytes_in", r.parser_bytes},
                    {"crc_errors", r.parser_crc_errors},
                    {"signed_frames", r.fc_signed_frames},
                    {"bad_signatures", r.fc_bad_signatures},
                    {"unsigned_refused", r.fc_unsigned_refused},
                    {"replayed_timestamps", r.fc_replayed},
                    {"old_timestamps", r.fc_old_timestamps},
                    {"param_reads", r.fc_param_reads}};
  if (!r.failure.empty()) j["failure"] = r.failure;
  j["frames"] = {{"sent", r.frames_sent},
                 {"dropped_by_scenario", r.frames_dropped},
                 {"skipped_renderer_busy", r.frames_skipped_busy},
                 {"late", r.frames_late},
                 {"render_ms_mean", r.render_ms_mean}};
  j["link_faults"] = {{"to_companion", faults_json(r.to_companion)},
                      {"to_fc", faults_json(r.to_fc)}};
  j["sim_time_s"] = r.sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.wall_time_s > 0 ? r.sim_time_s / r.wall_time_s : 0;
  j["cpu"] = {{"harness_s", r.cpu_s},
              {"harness_frac", r.wall_time_s > 0 ? r.cpu_s / r.wall_time_s : 0},
              {"companion_s", r.companion_cpu_s},
              {"companion_frac", r.wall_time_s > 0 ? r.companion_cpu_s / r.wall_time_s : 0}};
  j["loop"] = {
      {"ticks", r.ticks}, {"overruns_1ms", r.overruns}, {"max_overrun_ms", r.max_overrun_ms}};
  j["companion"] = {
      {"killed", r.companion_killed}, {"exit", r.companion_exit}, {"log", r.companion_log}};
  return j.dump();
}

}  // namespace perch::hil
