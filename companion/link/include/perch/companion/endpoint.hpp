// SPDX-License-Identifier: BSD-3-Clause
// The companion's one MAVLink endpoint (one per process).
//
// It owns the only parser of the bytes from the flight controller, the only
// encoder of this component (one sequence number for every frame it sends,
// as MAVLink numbers a component's frames and a receiver counts the gaps as
// loss) and the outbox those frames wait in until the caller writes them.
// Everything else that speaks MAVLink (LinkCore, NavHistory, the mission
// adapter) is a handler of decoded frames and writes through this object:
// each received byte is parsed once.
//
//   endpoint.on_bytes(rx, n, [&](const mav::Frame& f) {    // bytes -> frames
//     link.on_frame(f, now_us, endpoint);                   // handlers, in order
//     nav.on_frame(f);
//   });
//   link.poll(now_us, endpoint);                            // handlers send
//   serial.write(endpoint.take_output());                   // outbox -> port
//
// Signing (optional, EndpointSigning): MAVLink 2 message signing as
// perch/mavlink/signing.hpp implements the specification. The endpoint owns
// the one mav::Signing object, shared by its parser and encoder, so that
// every frame it sends (its own and the mission adapter's) is signed with
// one rising timestamp, and every frame it delivers to the handlers passed
// the signature, the per-stream timestamp rule and the unsigned policy.
// Refused frames never reach a handler; they are counted by reason
// (SigningHealth) and the first refusal of each reason is reported once, in
// words that say what to check (take_signing_reports). The key is held in
// the Signing object only: nothing here prints or returns it.
//
// Pure: no clock, no I/O (the caller passes the signing start timestamp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "perch/mavlink/messages.hpp"
#include "perch/mavlink/signing.hpp"

namespace perch::companion {

struct EndpointCounters {
  long frames_in = 0;             // decoded and handed to the handlers
  long frames_authenticated = 0;  // of those, with a verified signature
  long frames_out = 0;            // encoded into the outbox
  long bytes_out = 0;
};

// What the endpoint signs and verifies with.
struct EndpointSigning {
  mav::SigningConfig config;  // key, link id, unsigned policy (refuse all by default)
  // The local signing timestamp to start from [10 us since 2015-01-01 UTC]:
  // the wall clock (mav::signing_timestamp_now()), so that a restarted
  // companion never reuses a timestamp of its previous run.
  uint64_t start_timestamp = 0;
};

// The signing counters of the endpoint's parser (all 0 without signing).
struct SigningHealth {
  bool enabled = false;
  long authenticated = 0;      // frames delivered with a verified signature
  long unsigned_refused = 0;   // unsigned, and not on the accept list
  long bad_signatures = 0;     // signed with another key (or corrupted after the CRC)
  long replayed = 0;           // timestamp not above its stream's last one
  long old_timestamps = 0;     // new stream more than a minute behind local time
  long streams_full = 0;       // a 17th stream
  long unsigned_accepted = 0;  // delivered unauthenticated by the accept list
  long refused() const {
    return unsigned_refused + bad_signatures + replayed + old_timestamps + streams_full;
  }
};

class Endpoint {
 public:
  explicit Endpoint(
      uint8_t system_id = 1,
      uint8_t component_id = static_cast<uint8_t>(mav::MavComponent::kOnboardComputer),
      const std::optional<EndpointSigning>& signing = std::nullopt);

  // Parses bytes from the flight controller and calls on_frame(frame) for
  // each good frame (valid only during the call). With signing, only
  // frames that pass it.
  template <class F>
  void on_bytes(const uint8_t* data, std::size_t n, F&& on_frame) {
    parser_.feed(data, n, [&](const mav::Frame& f) {
      ++counters_.frames_in;
      if (f.authenticated) ++counters_.frames_authenticated;
      on_frame(f);
    });
    if (signing_) note_refusals();
  }

  // Encodes msg as this component's next frame into the outbox (signed
  // when signing is on).
  template <class M>
  void send(const M& msg) {
    uint8_t buf[mav::kMaxFrameLength];
    const std::size_t n = encoder_.encode(msg, buf, sizeof buf);
    out_.insert(out_.end(), buf, buf + n);
    ++counters_.frames_out;
    counters_.bytes_out += static_cast<long>(n);
  }

  // The outbox: every frame sent since the last call, in order.
  std::vector<uint8_t> take_output() {
    std::vector<uint8_t> out;
    out.swap(out_);
    return out;
  }

  // For a writer that encodes its own messages (the mission adapter): the
  // one encoder, so its frames continue this component's sequence (and are
  // signed like the others), and the outbox for the frames it encoded with it.
  mav::Encoder& encoder() { return encoder_; }
  void append_encoded(const std::vector<uint8_t>& frames) {
    out_.insert(out_.end(), frames.begin(), frames.end());
    counters_.bytes_out += static_cast<long>(frames.size());
  }
  uint8_t system_id() const { return encoder_.system_id(); }
  uint8_t component_id() const { return encoder_.component_id(); }

  const mav::ParserStats& parser_stats() const { return parser_.stats(); }
  const EndpointCounters& counters() const { return counters_; }

  bool signing_enabled() const { return signing_ != nullptr; }
  SigningHealth signing_health() const;
  // One line per refusal reason, the first time a frame is refused for it
  // (e.g. "signing: refused 1 frame with a bad signature: ..."); then empty
  // until another reason appears.
  std::vector<std::string> take_signing_reports();

 private:
  void note_refusals();

  mav::Parser parser_;
  mav::Encoder encoder_;
  // Owned here, pointed to by parser_ and encoder_: on the heap so that a
  // moved endpoint keeps their pointers valid.
  std::unique_ptr<mav::Signing> signing_;
  std::vector<uint8_t> out_;
  EndpointCounters counters_;
  SigningHealth reported_;  // counts at the last report, per reason
  std::vector<std::string> signing_reports_;
};

// For status lines: " | signing A authenticated, 0 refused", or with
// refusals " | signing A authenticated, refused N (unsigned U, bad signature
// B, replayed R, old O, streams full S)"; "" without signing.
std::string signing_status(const SigningHealth& h);

}  // namespace perch::companion
