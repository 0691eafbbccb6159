// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mavlink/signing.hpp"

#include "perch/mavlink/sha256.hpp"
#include "perch/mavlink/wire.hpp"

namespace perch::mav {

bool SigningConfig::accept_unsigned(uint32_t msgid) {
  unsigned_policy = UnsignedPolicy::kAcceptListed;
  for (size_t i = 0; i < unsigned_id_count; ++i) {
    if (unsigned_ids[i] == msgid) return true;
  }
  if (unsigned_id_count == kMaxUnsignedIds) return false;
  unsigned_ids[unsigned_id_count++] = msgid;
  return true;
}

const char* to_string(SignatureCheck check) {
  switch (check) {
    case SignatureCheck::kOk:
      return "ok";
    case SignatureCheck::kBadSignature:
      return "bad signature";
    case SignatureCheck::kReplayed:
      return "replayed timestamp";
    case SignatureCheck::kTooOld:
      return "timestamp more than one minute old";
    case SignatureCheck::kStreamsFull:
      return "too many signing streams";
  }
  return "?";
}

uint64_t read_signature_timestamp(const uint8_t* p) {
  uint64_t t = 0;
  for (int i = 5; i >= 0; --i)
    t = (t << 8) | p[i];
  return t;
}

Signing::Signing(const SigningConfig& config, uint64_t timestamp)
    : config_(config),
      timestamp_(timestamp > kSigningTimestampMax ? kSigningTimestampMax : timestamp) {}

void Signing::observe_timestamp(uint64_t t) {
  if (t > kSigningTimestampMax) t = kSigningTimestampMax;
  if (t > timestamp_) timestamp_ = t;
}

void Signing::signature_of(const uint8_t* frame, size_t signed_length, uint8_t out[6]) const {
  Sha256 h;
  h.update(config_.key.bytes, kSigningKeyLength);
  h.update(frame, signed_length);
  uint8_t digest[kSha256DigestLength];
  h.finish(digest);
  for (int i = 0; i < 6; ++i)
    out[i] = digest[i];
}

void Signing::sign(uint8_t* frame, size_t length) {
  uint8_t* sig = frame + length;
  sig[0] = config_.link_id;
  for (int i = 0; i < 6; ++i)
    sig[1 + i] = static_cast<uint8_t>(timestamp_ >> (8 * i));
  // 2^48 units of 10 us last until 2104; saturating there repeats the
  // last timestamp rather than wrapping to 2015.
  if (timestamp_ < kSigningTimestampMax) ++timestamp_;
  signature_of(frame, length + 7, sig + 7);
}

SignatureCheck Signing::verify(const uint8_t* frame, size_t length, uint8_t system_id,
                               uint8_t component_id) {
  if (length < kV2HeaderLength + kChecksumLength + kSignatureLength)
    return SignatureCheck::kBadSignature;
  uint8_t expected[6];
  signature_of(frame, length - 6, expected);
  // Compared without an early exit, so timing does not reveal how many
  // leading bytes of a forgery were right.
  uint8_t diff = 0;
  for (int i = 0; i < 6; ++i)
    diff = static_cast<uint8_t>(diff | (expected[i] ^ frame[length - 6 + i]));
  if (diff != 0) return SignatureCheck::kBadSignature;

  const uint8_t link_id = frame[length - kSignatureLength];
  const uint64_t t = read_signature_timestamp(frame + length - kSignatureLength + 1);
  Stream* stream = nullptr;
  for (size_t i = 0; i < stream_count_; ++i) {
    Stream& s = streams_[i];
    if (s.system_id == system_id && s.component_id == component_id && s.link_id == link_id) {
      stream = &s;
      break;
    }
  }
  if (stream != nullptr) {
    if (t <= stream->last_timestamp) return SignatureCheck::kReplayed;
  } else {
    if (t + kSigningNewStreamWindow < timestamp_) return SignatureCheck::kTooOld;
    if (stream_count_ == kMaxStreams) return SignatureCheck::kStreamsFull;
    stream = &streams_[stream_count_++];
    stream->system_id = system_id;
    stream->component_id = component_id;
    stream->link_id = link_id;
  }
  stream->last_timestamp = t;
  observe_timestamp(t);
  return SignatureCheck::kOk;
}

bool Signing::accepts_unsigned(uint32_t msgid) const {
  if (config_.unsigned_policy != UnsignedPolicy::kAcceptListed) return false;
  for (size_t i = 0; i < config_.unsigned_id_count; ++i) {
    if (config_.unsigned_ids[i] == msgid) return true;
  }
  return false;
}

}  // namespace perch::mav
