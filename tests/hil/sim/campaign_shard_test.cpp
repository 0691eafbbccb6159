// SPDX-License-Identifier: BSD-3-Clause
// perch-hil campaign --shard I/N and campaign merge (label hil): four shards
// of a six-run campaign, merged in shuffled order, give the unsharded
// campaign's runs.csv, per-run logs, summary and table byte for byte; the
// merge refuses a missing run, a run twice and shards of another campaign.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "perch/hil/campaign.hpp"

namespace perch::hil {
namespace {

namespace fs = std::filesystem;

std::string src(const std::string& rel) {
  const char* s = std::getenv("PERCH_SOURCE_DIR");
  return std::string(s ? s : ".") + "/" + rel;
}
std::string bin(const std::string& prog) {
  const char* b = std::getenv("PERCH_BIN_DIR");
  return std::string(b ? b : "build/bin") + "/" + prog;
}
std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}
// The exit status of `perch-hil campaign ARGS`, stdout to `out`.
int campaign(const std::string& args, const fs::path& out) {
  const std::string cmd = bin("perch-hil") + " campaign " + args + " > " + out.string() + " 2> " +
                          out.string() + ".err";
  return std::system(cmd.c_str()) >> 8;
}
// The table (stdout before the wall-time line).
std::string table(const fs::path& out) {
  const std::string t = read(out);
  return t.substr(0, t.find("  simulated"));
}
nlohmann::json summary_without_wall_time(const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(read(dir / "summary.json"));
  for (const char* k : {"wall_time_s", "jobs", "real_time_factor"})
    j.erase(k);
  return j;
}

TEST(CampaignShards, FourShardsMergedEqualTheUnshardedRun) {
  const fs::path root = fs::temp_directory_path() / "perch_campaign_shard_test";
  fs::remove_all(root);
  fs::create_directories(root);
  const std::string common = "--scenario " + src("hil/scenarios/calm.yaml") +
                             " --runs 6 --seed 7 --jobs 1 --no-plots --camera synthetic";
  ASSERT_EQ(campaign(common + " --out " + (root / "one").string(), root / "one.txt"), 0);
  for (int i = 0; i < 4; ++i) {
    const std::string d = (root / ("s" + std::to_string(i))).string();
    ASSERT_EQ(campaign(common + " --shard " + std::to_string(i) + "/4 --out " + d,
                       root / ("s" + std::to_string(i) + ".txt")),
              0);
  }
  // Runs 0 and 4 in shard 0, 1 and 5 in shard 1, 2 in 2, 3 in 3.
  EXPECT_TRUE(fs::exists(root / "s1" / "runs" / "run_005.csv"));
  EXPECT_FALSE(fs::exists(root / "s1" / "runs" / "run_002.csv"));
  const std::string shards = " " + (root / "s2").string() + " " + (root / "s0").string() + " " +
                             (root / "s3").string() + " " + (root / "s1").string();
  ASSERT_EQ(campaign("merge --no-plots --out " + (root / "merged").string() + shards,
                     root / "merged.txt"),
            0)
      << read(root.string() + "/merged.txt.err");

  EXPECT_EQ(read(root / "merged" / "runs.csv"), read(root / "one" / "runs.csv"));
  EXPECT_EQ(summary_without_wall_time(root / "merged"), summary_without_wall_time(root / "one"));
  EXPECT_EQ(table(root / "merged.txt"), table(root / "one.txt"));
  EXPECT_NE(table(root / "one.txt").find("landed          6 / 6"), std::string::npos);
  for (int i = 0; i < 6; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "run_%03d.csv", i);
    EXPECT_EQ(read(root / "merged" / "runs" / name), read(root / "one" / "runs" / name)) << name;
  }
  // shard.json's results (every double exactly) agree too.
  const nlohmann::json a = nlohmann::json::parse(read(root / "merged" / "shard.json"));
  const nlohmann::json b = nlohmann::json::parse(read(root / "one" / "shard.json"));
  EXPECT_EQ(a["results"], b["results"]);
  EXPECT_EQ(a["shard"], b["shard"]);

  // Refusals, each naming what is wrong.
  EXPECT_EQ(campaign("merge --out " + (root / "bad").string() + " " + (root / "s0").string() + " " +
                         (root / "s1").string() + " " + (root / "s2").string(),
                     root / "bad.txt"),
            2);
  EXPECT_NE(read(root.string() + "/bad.txt.err").find("run 3 of 6 is in none"), std::string::npos);
  EXPECT_EQ(
      campaign("merge --out " + (root / "bad").string() + shards + " " + (root / "s0").string(),
               root / "bad.txt"),
      2);
  EXPECT_NE(read(root.string() + "/bad.txt.err").find("is also in"), std::string::npos);
  ASSERT_EQ(campaign("--scenario " + src("hil/scenarios/calm.yaml") +
                         " --runs 6 --seed 8 --jobs 1 --no-plots --shard 3/4 --out " +
                         (root / "other").string(),
                     root / "other.txt"),
            0);
  EXPECT_EQ(campaign("merge --out " + (root / "bad").string() + " " + (root / "s0").string() + " " +
                         (root / "s1").string() + " " + (root / "s2").string() + " " +
                         (root / "other").string(),
                     root / "bad.txt"),
            2);
  EXPECT_NE(read(root.string() + "/bad.txt.err").find("seed differs"), std::string::npos);
  EXPECT_EQ(campaign(common + " --shard 4/4 --out " + (root / "bad").string(), root / "bad.txt"),
            2);
  fs::remove_all(root);
}

TEST(CampaignShards, ShardSlicesAndParsing) {
  uint32_t i = 0, n = 0;
  EXPECT_TRUE(parse_shard("3/4", &i, &n));
  EXPECT_EQ(i, 3u);
  EXPECT_EQ(n, 4u);
  for (const char* bad : {"4/4", "1/0", "-1/4", "1/", "/4", "a/4", "1/4x", "14"})
    EXPECT_FALSE(parse_shard(bad, &i, &n)) << bad;
  EXPECT_EQ(shard_runs(10, 1, 4), (std::vector<uint32_t>{1, 5, 9}));
  EXPECT_TRUE(shard_runs(2, 3, 4).empty());  // more shards than runs: an empty shard
  std::string err;
  ShardManifest m;
  std::vector<RunResult> r;
  EXPECT_FALSE(from_shard_json("{\"scenario\":1}", &m, &r, &err));
  EXPECT_NE(err.find("'scenario' is not a string"), std::string::npos) << err;
}

}  // namespace
}  // namespace perch::hil
