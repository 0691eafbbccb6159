// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// MAVLink 2 message signing (the MAVLink "Message Signing" specification),
// shared by one endpoint's Encoder and Parser.
//
// A signed v2 frame has incompat flag 0x01 and 13 more bytes after its
// checksum: link id (1), timestamp (6, little-endian, units of 10 us since
// 2015-01-01 00:00:00 UTC) and signature (6):
//
//   signature = first 6 bytes of SHA-256(secret_key[32] + header[10] +
//               payload + checksum[2] + link_id[1] + timestamp[6])
//
// i.e. of the key followed by every byte of the frame before the signature
// field itself, STX included.
//
// Sending: every frame gets the local timestamp, which then advances by one,
// so no two frames of a link carry the same timestamp. The local timestamp
// starts from wall time (the constructor's argument; the host helper
// signing_timestamp_now() in perch/mavlink/signing_key_file.hpp reads the
// clock), is brought forward by observe_timestamp() and by every accepted
// incoming timestamp, and never goes back.
//
// Receiving (the specification's rules, as the C library and pymavlink
// apply them): the signature must match the key; per stream (system id,
// component id, link id) the timestamp must be above the last accepted one
// (equal counts as a replay); a stream not seen before is accepted only if
// its timestamp is at most one minute (6 000 000 units) behind the local
// timestamp. A timestamp ahead of local time is accepted (the sender holds
// the key) and moves the local timestamp forward, as in the references: a
// flight controller without a wall clock starts at 0 and so accepts its
// first peer. Last timestamps are kept for kMaxStreams streams; a further
// new stream is refused (kStreamsFull) rather than evicting one, which
// would reopen it to replays. The signature is checked before any
// timestamp is recorded, so a forged frame changes nothing.
//
// Unsigned frames: refused, or accepted for a listed set of message ids
// (e.g. HEARTBEAT, RADIO_STATUS from a radio that cannot sign). A listed
// message with a failed signature is accepted too, unauthenticated, as the
// references' accept_unsigned callback does.
//
// No heap, no exceptions, no clock reads: usable in firmware.
#include <cstddef>
#include <cstdint>

namespace perch::mav {

inline constexpr size_t kSigningKeyLength = 32;
/// 2015-01-01 00:00:00 UTC in Unix seconds: the origin of timestamps.
inline constexpr uint64_t kSigningEpochUnixS = 1420070400;
/// How far behind the local timestamp a new stream may start [10 us].
inline constexpr uint64_t kSigningNewStreamWindow = 6000000;  // one minute
/// Largest 48-bit timestamp.
inline constexpr uint64_t kSigningTimestampMax = (uint64_t{1} << 48) - 1;

/// Timestamp [10 us since 2015-01-01] of a Unix time [us]; 0 before 2015.
constexpr uint64_t signing_timestamp_from_unix_us(uint64_t unix_us) {
  constexpr uint64_t epoch_us = kSigningEpochUnixS * 1000000;
  return unix_us <= epoch_us ? 0 : (unix_us - epoch_us) / 10;
}

struct SigningKey {
  uint8_t bytes[kSigningKeyLength] = {};
};

enum class UnsignedPolicy : uint8_t {
  kRefuse,        ///< every unsigned frame is refused
  kAcceptListed,  ///< unsigned frames of the listed message ids are accepted
};

struct SigningConfig {
  static constexpr size_t kMaxUnsignedIds = 8;

  SigningKey key;
  uint8_t link_id = 0;        ///< written into outgoing signatures
  bool sign_outgoing = true;  ///< false: verify incoming frames only
  UnsignedPolicy unsigned_policy = UnsignedPolicy::kRefuse;
  uint32_t unsigned_ids[kMaxUnsignedIds] = {};  ///< for kAcceptListed
  uint8_t unsigned_id_count = 0;

  /// Adds a message id accepted unsigned (and sets kAcceptListed). False if
  /// the list is full.
  bool accept_unsigned(uint32_t msgid);
};

enum class SignatureCheck : uint8_t {
  kOk,
  kBadSignature,  ///< does not match the key
  kReplayed,      ///< timestamp not above the stream's last one
  kTooOld,        ///< new stream more than one minute behind local time
  kStreamsFull,   ///< new stream and no room to record it
};

const char* to_string(SignatureCheck check);

/// The 48-bit little-endian timestamp at p.
uint64_t read_signature_timestamp(const uint8_t* p);

class Signing {
 public:
  static constexpr size_t kMaxStreams = 16;

  struct Stream {
    uint8_t system_id;
    uint8_t component_id;
    uint8_t link_id;
    uint64_t last_timestamp;
  };

  /// timestamp: the local timestamp to start from [10 us since 2015-01-01],
  /// normally wall time (signing_timestamp_from_unix_us).
  Signing(const SigningConfig& config, uint64_t timestamp);

  const SigningConfig& config() const { return config_; }
  bool sign_outgoing() const { return config_.sign_outgoing; }

  /// The next timestamp to send; it is at least this far on.
  uint64_t timestamp() const { return timestamp_; }
  /// Brings the local timestamp forward to t (wall time, a stored value);
  /// never moves it back.
  void observe_timestamp(uint64_t t);

  /// Appends the 13-byte signature to the frame in frame[0, length) (a v2
  /// frame whose incompat flags already have the signed bit, its checksum
  /// included), using and advancing the local timestamp. frame must have
  /// room for length + 13 bytes.
  void sign(uint8_t* frame, size_t length);

  /// Checks the signed frame in frame[0, length) (signature included) from
  /// system_id/component_id, and records its timestamp if it passes.
  SignatureCheck verify(const uint8_t* frame, size_t length, uint8_t system_id,
                        uint8_t component_id);

  /// Whether the unsigned policy accepts an unsigned frame of msgid.
  bool accepts_unsigned(uint32_t msgid) const;

  size_t stream_count() const { return stream_count_; }
  const Stream& stream(size_t i) const { return streams_[i]; }

 private:
  void signature_of(const uint8_t* frame, size_t signed_length, uint8_t out[6]) const;

  SigningConfig config_;
  uint64_t timestamp_;
  Stream streams_[kMaxStreams] = {};
  uint8_t stream_count_ = 0;
};

}  // namespace perch::mav
