// SPDX-License-Identifier: BSD-3-Clause
// perch-replay end to end: the committed fixture against its committed
// expected output (the change indication: any numerical change of the
// library shows up here and in review), the estimator variants, and error
// messages. Also keeps the generated artefacts in sync with their sources:
// the README parameter reference and the Cortex-M fixture array.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct ProcessResult {
  int status = -1;
  std::string out;
};

std::string bin(const char* name) {
  const char* dir = std::getenv("PERCH_BIN_DIR");
  return std::string(dir != nullptr ? dir : "build/bin") + "/" + name;
}

ProcessResult run(const std::string& cmd) {
  ProcessResult r;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0)
    r.out.append(buf, n);
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::stringstream s(text);
  std::string l;
  while (std::getline(s, l))
    v.push_back(l);
  return v;
}

const char* kFixture = "firmware/tools/fixtures/flight_3s.jsonl";
const char* kExpected = "firmware/tools/fixtures/flight_3s.expected.jsonl";

// Equal keys and values; numbers within 2e-6 (six printed decimals).
::testing::AssertionResult same_line(const std::string& a, const std::string& b) {
  const auto ja = nlohmann::json::parse(a), jb = nlohmann::json::parse(b);
  if (ja.size() != jb.size()) return ::testing::AssertionFailure() << "keys differ";
  for (auto it = ja.begin(); it != ja.end(); ++it) {
    if (!jb.contains(it.key())) return ::testing::AssertionFailure() << it.key() << " missing";
    const auto& va = it.value();
    const auto& vb = jb[it.key()];
    auto num_eq = [](const nlohmann::json& x, const nlohmann::json& y) {
      return std::fabs(x.get<double>() - y.get<double>()) <= 2e-6;
    };
    bool eq = true;
    if (va.is_array() && vb.is_array() && va.size() == vb.size()) {
      for (size_t i = 0; i < va.size(); ++i)
        eq &= num_eq(va[i], vb[i]);
    } else if (va.is_number_float() || vb.is_number_float()) {
      eq = va.is_number() && vb.is_number() && num_eq(va, vb);
    } else {
      eq = va == vb;
    }
    if (!eq) return ::testing::AssertionFailure() << it.key() << ": " << va << " vs " << vb;
  }
  return ::testing::AssertionSuccess();
}

TEST(FwPerchReplay, FixtureMatchesTheCommittedExpectedOutput) {
  const ProcessResult r = run(bin("perch-replay") + " < " + kFixture);
  ASSERT_EQ(r.status, 0);
  const auto got = lines(r.out), want = lines(read_file(kExpected));
  ASSERT_EQ(got.size(), want.size());
  ASSERT_EQ(got.size(), 1200u);  // one line per nav tick
  int fused = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_TRUE(same_line(got[i], want[i])) << "line " << i + 1;
    fused += got[i].find("\"fused\":true") != std::string::npos;
  }
  EXPECT_GT(fused, 45);  // ticks with a fusion (79 observations, some arrive together)
  for (const char* reason : {"outlier", "stale", "from_future", "out_of_order"}) {
    EXPECT_NE(r.out.find(std::string("\"rejected\":\"") + reason + "\""), std::string::npos)
        << reason;
  }
}

TEST(FwPerchReplay, EstimatorVariantsAndParametersChangeTheOutput) {
  const ProcessResult full = run(bin("perch-replay") + " --estimator full < " + kFixture);
  const ProcessResult arrival = run(bin("perch-replay") + " --estimator on-arrival < " + kFixture);
  const ProcessResult lag = run(
      bin("perch-replay") + " --estimator fixed-lag --param PLND_FIXED_LAG_S=0.1 < " + kFixture);
  ASSERT_EQ(full.status, 0);
  ASSERT_EQ(arrival.status, 0);
  ASSERT_EQ(lag.status, 0);
  EXPECT_EQ(full.out, read_file(kExpected));
  EXPECT_NE(arrival.out, full.out);
  EXPECT_NE(lag.out, full.out);
  EXPECT_EQ(lines(arrival.out).size(), 1200u);
  const ProcessResult sp = run(bin("perch-replay") + " --setpoints < " + kFixture);
  EXPECT_NE(sp.out.find("\"state\":\"tracking\""), std::string::npos);
}

TEST(FwPerchReplay, BadInputNamesTheLineAndKey) {
  const std::string tool = bin("perch-replay");
  ProcessResult r =
      run("printf '%s\\n' '{\"type\":\"nav\",\"t_us\":1,\"q\":[1,0,0,0],"
          "\"vel_ned_mps\":[0,0,0],\"pos_ned_m\":[0,0,0]}' '{\"type\":\"nav\",\"t_us\":2}' | " +
          tool + " 2>&1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("stdin:2: key 'q' missing"), std::string::npos) << r.out;
  r = run("echo '{\"type\":\"target\",\"t_us\":5,\"pos_body_m\":[0,0]}' | " + tool + " 2>&1");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("stdin:1: key 'pos_body_m' must be an array of 3 numbers"),
            std::string::npos)
      << r.out;
  r = run("echo 'nope' | " + tool + " 2>&1");
  EXPECT_NE(r.out.find("stdin:1: not valid JSON"), std::string::npos) << r.out;
  r = run(tool + " --param PLND_NSE_FRAC=0.9 < /dev/null 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--param PLND_NSE_FRAC=0.9: value above maximum"), std::string::npos)
      << r.out;
  r = run(tool + " --estimator sideways < /dev/null 2>&1");
  EXPECT_EQ(r.status, 2);
  // A former name is refused, naming the new one (it read like ArduPilot's).
  r = run(tool + " --param PLND_LAG_S=0.1 < /dev/null 2>&1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("--param PLND_LAG_S=0.1: renamed to PLND_FIXED_LAG_S"), std::string::npos)
      << r.out;
}

TEST(FwGeneratedFiles, ReadmeParameterReferenceIsInSync) {
  const ProcessResult r = run(bin("perch-fw-params-md"));
  ASSERT_EQ(r.status, 0);
  const std::string readme = read_file("firmware/README.md");
  const std::string begin = "<!-- PARAMS BEGIN (perch-fw-params-md) -->\n";
  const std::string end = "<!-- PARAMS END -->";
  const size_t a = readme.find(begin), b = readme.find(end);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  EXPECT_EQ(readme.substr(a + begin.size(), b - a - begin.size()), r.out)
      << "regenerate: build/bin/perch-fw-params-md and paste between the markers";
}

TEST(FwGeneratedFiles, CortexMFixtureArrayIsInSync) {
  const ProcessResult r = run(bin("perch-fw-fixture-to-c") + " " + kFixture);
  ASSERT_EQ(r.status, 0);
  EXPECT_EQ(r.out, read_file("firmware/port/replay_fixture.inc"))
      << "regenerate: build/bin/perch-fw-fixture-to-c " << kFixture
      << " > firmware/port/replay_fixture.inc";
}

}  // namespace
