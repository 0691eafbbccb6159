// SPDX-License-Identifier: BSD-3-Clause
// `perch-companion run|mission --config FILE`: the service wrapper around the
// command (service_runtime.hpp says what it adds).
#include <chrono>
#include <iostream>
#include <vector>

#include "commands.hpp"
#include "service_config.hpp"
#include "service_runtime.hpp"

namespace perch::companion {

int service_main(const std::string& command, int argc, char** argv) {
  const std::string who = "perch-companion " + command + ": ";
  std::string config_path;
  for (int i = 2; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--config") config_path = argv[i + 1];
  }
  auto config = load_service_config(config_path);
  auto expanded = expand_config_option(argc, argv, 2);
  if (!config || !expanded) {
    std::cerr << who << (config ? expanded.error() : config.error()) << std::endl;
    return 2;
  }
  const Notifier notifier = Notifier::from_environment();
  const int64_t ping_period_us = 1'000'000;
  int64_t last_ping_us = -ping_period_us;
  ConsoleTee tee;
  const std::string log_path = config->log_dir + "/perch-companion-" + command + ".log";
  const ConsoleTee::LineHook feed_watchdog = [&](const std::string& line) {
    const int64_t now_us = std::chrono::duration_cast<std::chrono::microseconds>(
                               std::chrono::steady_clock::now().time_since_epoch())
                               .count();
    if (now_us - last_ping_us < ping_period_us) return;
    last_ping_us = now_us;
    (void)notifier.send("WATCHDOG=1\nSTATUS=" + line);
  };
  if (auto started = tee.start(log_path, feed_watchdog); !started) {
    // The journal still gets everything (and the watchdog its lines); the
    // log folder is doctor's to check.
    if (auto console = tee.start("", feed_watchdog); !console) {
      std::cerr << who << console.error() << std::endl;
      return 2;
    }
    std::cerr << who << started.error() << "; logging to the console only" << std::endl;
  }
  std::vector<char*> args;
  for (auto& a : expanded.value())
    args.push_back(a.data());
  args.push_back(nullptr);
  if (auto r = notifier.send("READY=1\nSTATUS=" + command + " starting"); !r)
    std::cerr << who << r.error() << std::endl;
  const int n = static_cast<int>(args.size()) - 1;
  const int status =
      command == "run" ? run_command(n, args.data()) : mission_command(n, args.data());
  // The tee drains the console first, so every line's watchdog ping is sent
  // before STOPPING=1 (its reader thread would otherwise race the exit).
  tee.stop();
  (void)notifier.send("STOPPING=1");
  return status;
}

}  // namespace perch::companion
