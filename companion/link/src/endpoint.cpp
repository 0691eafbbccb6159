// SPDX-License-Identifier: BSD-3-Clause
#include "perch/companion/endpoint.hpp"

namespace perch::companion {

namespace {

std::string plural(long n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

}  // namespace

Endpoint::Endpoint(uint8_t system_id, uint8_t component_id,
                   const std::optional<EndpointSigning>& signing)
    : encoder_(system_id, component_id) {
  if (signing) {
    signing_ = std::make_unique<mav::Signing>(signing->config, signing->start_timestamp);
    parser_.set_signing(signing_.get());
    encoder_.set_signing(signing_.get());
    reported_.enabled = true;
  }
}

SigningHealth Endpoint::signing_health() const {
  SigningHealth h;
  if (!signing_) return h;
  const mav::ParserStats& s = parser_.stats();
  h.enabled = true;
  h.authenticated = counters_.frames_authenticated;
  h.unsigned_refused = s.unsigned_refused;
  h.bad_signatures = s.bad_signatures;
  h.replayed = s.replayed_timestamps;
  h.old_timestamps = s.old_timestamps;
  h.streams_full = s.signing_streams_full;
  h.unsigned_accepted = s.unsigned_accepted;
  return h;
}

// The parser counts refusals without handing the frame out; a reason seen
// for the first time is put into words once (the status line keeps counting).
void Endpoint::note_refusals() {
  const SigningHealth now = signing_health();
  struct Reason {
    long SigningHealth::*count;
    const char* one;
    const char* many;
    const char* why;
  };
  static const Reason kReasons[] = {
      {&SigningHealth::bad_signatures, "frame with a bad signature", "frames with a bad signature",
       "signed with another key: the flight controller's key must be this key file's"},
      {&SigningHealth::unsigned_refused, "unsigned frame", "unsigned frames",
       "the flight controller does not sign (set up its key), or allow the message with "
       "--accept-unsigned / accept_unsigned"},
      {&SigningHealth::replayed, "replayed frame", "replayed frames",
       "timestamp not above the last one of its stream: a replay, or two senders with one "
       "identity"},
      {&SigningHealth::old_timestamps, "frame with an old timestamp",
       "frames with an old timestamp",
       "a new stream more than a minute behind this computer's signing clock (is this "
       "clock ahead of the flight controller's?)"},
      {&SigningHealth::streams_full, "frame of a new stream", "frames of new streams",
       "already 16 signing streams (system, component, link) on this link"},
  };
  for (const Reason& r : kReasons) {
    const long n = now.*(r.count);
    if (n > 0 && reported_.*(r.count) == 0) {
      signing_reports_.push_back("signing: refused " + plural(n, r.one, r.many) + ": " + r.why);
      reported_.*(r.count) = n;
    }
  }
}

std::vector<std::string> Endpoint::take_signing_reports() {
  std::vector<std::string> out;
  out.swap(signing_reports_);
  return out;
}

std::string signing_status(const SigningHealth& h) {
  if (!h.enabled) return "";
  std::string s = " | signing " + std::to_string(h.authenticated) + " authenticated";
  if (h.unsigned_accepted > 0)
    s += ", " + std::to_string(h.unsigned_accepted) + " unsigned accepted";
  if (h.refused() == 0) return s + ", 0 refused";
  return s + ", refused " + std::to_string(h.refused()) + " (unsigned " +
         std::to_string(h.unsigned_refused) + ", bad signature " +
         std::to_string(h.bad_signatures) + ", replayed " + std::to_string(h.replayed) + ", old " +
         std::to_string(h.old_timestamps) + ", streams full " + std::to_string(h.streams_full) +
         ")";
}

}  // namespace perch::companion
