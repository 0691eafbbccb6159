// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Campaign statistics: the summary of many landing runs (summary.json and
// the table perch-hil-campaign prints), and the shards of a campaign: a
// deterministic slice of its runs (run i belongs to shard i mod N) whose
// results (shard.json, every number written to round-trip exactly) merge
// into the same runs.csv, summary and table as the unsharded campaign.
#include <map>
#include <string>
#include <vector>

#include "perch/hil/landing_run.hpp"

namespace perch::hil {

struct Percentiles {
  double p50 = 0, p95 = 0, max = 0;
};
/// Linear-interpolated percentiles of `v` (empty: all zero).
Percentiles percentiles(std::vector<double> v);

struct CampaignSummary {
  std::string scenario;
  std::string estimator;
  uint32_t runs = 0;
  uint32_t landed = 0;
  uint32_t precision = 0;
  uint32_t within_5cm = 0, within_10cm = 0, within_15cm = 0;
  Percentiles landing_error_m;
  Percentiles yaw_error_deg;  // of |error|
  double est_rmse_m = 0;      // RMS over runs of each run's RMSE
  Percentiles time_to_land_s;
  double sim_time_s = 0;
  // The firmware's TargetState at the end of each run (every run, landed or
  // not): a failed acquisition shows as acquire_land / acquire_hold /
  // acquire_failed, never as a precision landing.
  std::map<std::string, uint32_t> final_states;
};

CampaignSummary summarize(const std::string& scenario, const std::string& estimator,
                          const std::vector<RunResult>& runs);
/// summary.json text (the keys of issue 5 plus counts).
std::string to_json(const CampaignSummary& s, double wall_s, unsigned jobs);
/// A fixed-width table for stdout.
std::string to_table(const CampaignSummary& s);

/// runs.csv: the header and one line per result, in the given order.
std::string runs_csv(const std::vector<RunResult>& results);

/// Shard I of N (0 <= I < N): the runs i < `runs` with i mod N == I.
std::vector<uint32_t> shard_runs(uint32_t runs, uint32_t index, uint32_t count);
/// Parses "I/N" (0 <= I < N <= 100000); false on anything else.
bool parse_shard(const std::string& text, uint32_t* index, uint32_t* count);

/// What a campaign directory's shard.json records besides its results; the
/// fields up to `scenario_hash` must agree for shards to merge.
struct ShardManifest {
  std::string scenario;
  std::string estimator;
  std::string camera;
  uint64_t seed = 0;
  uint32_t runs = 0;           // of the whole campaign
  uint64_t scenario_hash = 0;  // FNV-1a 64 of the scenario file's bytes
  uint32_t shard_index = 0, shard_count = 1;
  double wall_s = 0;
  unsigned jobs = 1;
};
/// FNV-1a, 64 bit.
uint64_t fnv1a64(const std::string& bytes);

/// shard.json text: the manifest and `results` (every field of RunResult
/// that runs.csv, the summary or the plots read; doubles round-trip).
std::string to_shard_json(const ShardManifest& m, const std::vector<RunResult>& results);
/// Parses shard.json text; on failure false with `*error` naming the key.
bool from_shard_json(const std::string& text, ShardManifest* m, std::vector<RunResult>* results,
                     std::string* error);

/// Merges shards (any order): checks they belong to one campaign and hold
/// every run exactly once; returns the results in run order and the merged
/// manifest (shard 0/1, wall time and jobs summed). `names` label the
/// errors (e.g. the directories).
bool merge_shards(const std::vector<ShardManifest>& manifests,
                  const std::vector<std::vector<RunResult>>& results,
                  const std::vector<std::string>& names, ShardManifest* merged,
                  std::vector<RunResult>* merged_results, std::string* error);

}  // namespace perch::hil
