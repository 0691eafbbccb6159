// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mission/mission_session.hpp"

namespace perch::mission {

TickResult MissionSession::tick(std::uint64_t now_us, const std::vector<mav::Frame>& rx,
                                const CompanionState& companion, mav::Encoder& encoder) {
  for (const mav::Frame& f : rx)
    adapter_.on_frame(f, now_us);
  StepInput in = adapter_.take_input(now_us);
  in.pads = companion.pads;
  in.link.last_frame_us = companion.last_frame_us;
  in.link.time_synced = companion.time_synced;
  in.link.autopilot = companion.autopilot;
  in.start_requested = companion.start_requested;
  in.abort_requested = companion.abort_requested;
  in.measurement_done = companion.measurement_done;
  in.layout_order = companion.layout_order;
  in.events = companion.events;
  const StepOutput out = mission_.step(now_us, in);
  log_.record(now_us, mission_, in, out);
  TickResult r;
  r.bytes = adapter_.encode(out.intents, now_us, encoder);
  for (const Intent& i : out.intents) {
    if (const auto* s = std::get_if<LandingTargetStreamIntent>(&i))
      r.landing_target_stream.push_back(*s);
  }
  r.events = out.events;
  r.finished = mission_.finished();
  return r;
}

}  // namespace perch::mission
