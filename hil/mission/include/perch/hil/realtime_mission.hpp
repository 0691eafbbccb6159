// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A one-vehicle mission in real time over a pseudo-terminal, with the real
// `perch-companion mission` as a child process (the landing's real-time
// harness, hil/realtime, supplies the pty, the child process and the frame
// streamer):
//
//   perch-hil-mission --realtime (this process)         perch-companion mission (child)
//   400 Hz loop on CLOCK_MONOTONIC:                      --serial /dev/pts/N
//     MissionWorld (sim + FC + precision landing)        --frames-socket SOCK
//     MavlinkEndpoint <-> pty master ================== pty slave
//     capture instants --> FrameStreamer thread ======= frames with capture times
//                                                         --fleet F --vehicle V --log V.jsonl
//
// Frames stream at the conditions' camera rate for the whole flight (the
// harness does not know when the companion needs them). The run ends when
// the companion exits (it does when its mission is finished), or at the
// limit (a hang). Landing truth is taken whenever the vehicle rests on the
// structure near a pad; the companion's own results come from the summary
// record of its log.
#include <string>

#include "perch/companion/expected.hpp"
#include "perch/hil/mission_runner.hpp"

namespace perch::hil {

struct RealtimeMissionOptions {
  std::string companion_path;  // perch-companion executable
  int supersample = 1;
};

companion::Expected<MissionRunResult> run_mission_realtime(const WorldConfig& world,
                                                           const MissionRunOptions& options,
                                                           const RealtimeMissionOptions& realtime);

}  // namespace perch::hil
