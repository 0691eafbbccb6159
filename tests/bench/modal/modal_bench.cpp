// SPDX-License-Identifier: BSD-3-Clause
// Benchmarks of the FDD pipeline on a 10-minute, two-channel, 100 Hz record (60000 x 2), as
// the paper's nodes record it, and of the simulation that produces it. Each case repeats 7
// times and reports mean, median, stddev and max.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <sstream>

#include "perch/modal/analysis.hpp"
#include "perch/structure/experiment.hpp"
#include "perch/structure/record_csv.hpp"

namespace pm = perch::modal;
namespace ps = perch::structure;

namespace {

const ps::Experiment& experiment() {
  static const ps::Experiment ex = [] {
    ps::ExperimentConfig c;
    c.landing_error_m = 0.05;
    c.seed = 1;
    return ps::run_experiment(c, nullptr);
  }();
  return ex;
}

const std::string& csv_text(size_t setup) {
  static std::vector<std::string> text = [] {
    std::vector<std::string> t;
    for (const auto& r : experiment().records) {
      std::ostringstream os;
      ps::write_record_csv(os, r);
      t.push_back(os.str());
    }
    return t;
  }();
  return text[setup];
}

const std::vector<pm::Record>& records() {
  static const std::vector<pm::Record> r = [] {
    std::vector<pm::Record> out;
    for (size_t k = 0; k < experiment().records.size(); ++k) {
      std::istringstream in(csv_text(k));
      out.push_back(pm::parse_record(in, "setup.csv").value());
    }
    return out;
  }();
  return r;
}

double max_of(const std::vector<double>& v) {
  return *std::max_element(v.begin(), v.end());
}

void BM_ParseRecord10min(benchmark::State& state) {
  const std::string& text = csv_text(0);  // simulated outside the timing
  for (auto _ : state) {
    std::istringstream in(text);
    auto r = pm::parse_record(in, "setup1.csv");
    benchmark::DoNotOptimize(r);
  }
}

void BM_WelchCsd10min(benchmark::State& state) {
  const pm::Record& r = records()[0];
  pm::WelchOptions o;
  o.segment_length = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto csd = pm::welch_csd(r.acc_mps2, r.sample_rate_hz, o);
    benchmark::DoNotOptimize(csd);
  }
}

void BM_AnalyseOneSetup10min(benchmark::State& state) {
  const std::vector<pm::Record> one = {records()[0]};
  for (auto _ : state) {
    auto a = pm::analyse(one, {}, pm::AnalysisOptions{});
    benchmark::DoNotOptimize(a);
  }
}

void BM_AnalyseTwoSetups10min(benchmark::State& state) {
  const std::vector<pm::Record>& two = records();
  for (auto _ : state) {
    auto a = pm::analyse(two, {}, pm::AnalysisOptions{});
    benchmark::DoNotOptimize(a);
  }
}

void BM_SimulateSetup10min(benchmark::State& state) {
  ps::ExperimentConfig c;
  c.setups = {{1, 2}};
  for (auto _ : state) {
    auto ex = ps::run_experiment(c, nullptr);
    benchmark::DoNotOptimize(ex);
  }
}

}  // namespace

BENCHMARK(BM_ParseRecord10min)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(7)
    ->ComputeStatistics("max", max_of);
BENCHMARK(BM_WelchCsd10min)
    ->Arg(1024)
    ->Arg(2048)
    ->Arg(4096)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(7)
    ->ComputeStatistics("max", max_of);
BENCHMARK(BM_AnalyseOneSetup10min)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(7)
    ->ComputeStatistics("max", max_of);
BENCHMARK(BM_AnalyseTwoSetups10min)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(7)
    ->ComputeStatistics("max", max_of);
BENCHMARK(BM_SimulateSetup10min)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(3)
    ->ComputeStatistics("max", max_of);
BENCHMARK_MAIN();
