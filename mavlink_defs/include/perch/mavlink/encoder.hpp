// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// MAVLink v2 frame encoder. Payload trailing zeros are truncated (keeping at
// least one byte) as the v2 specification requires; compat flags are 0. The
// checksum is CRC-16/MCRF4XX over the frame after the STX, followed by the
// message's CRC_EXTRA. With a Signing object that signs outgoing frames,
// incompat flag 0x01 is set and the 13-byte signature follows the checksum
// (perch/mavlink/signing.hpp); without one frames are unsigned, byte for
// byte as the reference implementations write them.
#include <cstddef>
#include <cstdint>

#include "perch/mavlink/wire.hpp"

namespace perch::mav {

class Signing;

/// Header fields of a frame to write.
struct FrameHeader {
  uint8_t sequence = 0;
  uint8_t system_id = 0;
  uint8_t component_id = 0;
  uint32_t msgid = 0;
};

/// Writes one v2 frame of a packed payload of `length` bytes (the message's
/// maximum length) into out, signed if signing is given and signs outgoing
/// frames. Returns the frame length, or 0 if capacity is too small or
/// length exceeds kMaxPayloadLength (the signing timestamp then does not
/// advance).
size_t encode_frame(const FrameHeader& header, uint8_t crc_extra, const uint8_t* payload,
                    size_t length, uint8_t* out, size_t capacity, Signing* signing = nullptr);

/// Encodes messages of one component, numbering its frames.
class Encoder {
 public:
  Encoder(uint8_t system_id, uint8_t component_id)
      : system_id_(system_id), component_id_(component_id) {}

  /// Writes msg as a v2 frame into out. Returns its length (at most
  /// kMaxUnsignedFrameLength unsigned, kMaxFrameLength signed), or 0 if it
  /// does not fit; the sequence number advances only when a frame is
  /// written.
  template <class M>
  size_t encode(const M& msg, uint8_t* out, size_t capacity) {
    uint8_t payload[M::kMaxLength];
    msg.pack(payload);
    return encode_payload(M::kId, M::kCrcExtra, payload, M::kMaxLength, out, capacity);
  }

  /// As encode() for a payload packed elsewhere (e.g. from JSON).
  size_t encode_payload(uint32_t msgid, uint8_t crc_extra, const uint8_t* payload, size_t length,
                        uint8_t* out, size_t capacity);

  /// Signs every frame from now on with signing (nullptr: unsigned). Not
  /// owned; usually the same object as the endpoint's Parser uses.
  void set_signing(Signing* signing) { signing_ = signing; }
  Signing* signing() const { return signing_; }

  uint8_t sequence() const { return sequence_; }  ///< of the next frame
  void set_sequence(uint8_t sequence) { sequence_ = sequence; }
  uint8_t system_id() const { return system_id_; }
  uint8_t component_id() const { return component_id_; }

 private:
  uint8_t system_id_;
  uint8_t component_id_;
  uint8_t sequence_ = 0;
  Signing* signing_ = nullptr;
};

}  // namespace perch::mav
