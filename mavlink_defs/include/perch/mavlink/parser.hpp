// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Byte-at-a-time parser for MAVLink v1 and v2 frames.
//
// Model: the parser keeps the bytes of the frame candidate it is assembling
// (at most one maximal frame) plus any bytes still to be rescanned. A
// candidate starts at an STX byte (0xFD for v2, 0xFE for v1). Once its
// header is in, the message id must be in the table and the incompat flags
// known (only "signed"). The complete frame must match CRC-16/MCRF4XX over
// everything after the STX (the whole payload as received) followed by the
// message's CRC_EXTRA.
//
// Payload length: as pymavlink and the MAVLink C library do (the C
// library's MAVLINK_CHECK_MESSAGE_LENGTH is off by default), a frame of any
// length is accepted, v1 and v2 alike. The known fields are read from the
// payload: a shorter payload is zero-filled to the message's maximum length
// (v2 trailing-zero truncation, or a v1 sender with an older definition),
// bytes beyond the maximum length (extension fields this XML does not know)
// are ignored and counted in long_payloads.
//
// Signing: without a Signing object (set_signing), a signed frame's 13-byte
// signature is skipped and the frame flagged is_signed, not authenticated.
// With one, a signed frame is delivered only if its signature and timestamp
// pass Signing::verify (perch/mavlink/signing.hpp), and an unsigned frame
// only if the unsigned policy lets its message through; a refused frame is
// consumed whole (its checksum was right: it is a frame, not a false start)
// and counted by its reason.
//
// When a candidate is rejected, only its STX byte is dropped and the bytes
// after it are scanned again, so a valid frame hidden behind a false start
// (garbage that looked like a header) is never lost. A rejection that starts
// inside the claimed extent of an earlier rejected candidate is counted as
// a rescan reject, so the per-kind counters count frames, not false starts.
//
// No heap, no exceptions: usable in firmware. All state is in the object
// (984 bytes on x86-64).
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>

#include "perch/mavlink/wire.hpp"

namespace perch::mav {

class Signing;

/// One received frame. The payload is zero-filled beyond payload_length up
/// to the message's maximum length, so it can be unpacked directly.
struct Frame {
  uint32_t msgid = 0;
  uint8_t version = 0;  ///< 1 or 2
  uint8_t sequence = 0;
  uint8_t system_id = 0;
  uint8_t component_id = 0;
  uint8_t incompat_flags = 0;  ///< v2 only
  uint8_t compat_flags = 0;    ///< v2 only
  uint8_t payload_length = 0;  ///< bytes on the wire (may exceed the maximum length)
  bool is_signed = false;      ///< a 13-byte signature followed
  /// The signature was verified by the parser's Signing (false when the
  /// parser has none, and for unsigned frames let through by the policy).
  bool authenticated = false;
  uint8_t link_id = 0;               ///< of the signature, if signed
  uint64_t signature_timestamp = 0;  ///< of the signature [10 us since 2015-01-01], if signed
  const MessageInfo* info = nullptr;
  alignas(8) uint8_t payload[kMaxPayloadLength] = {};
};

/// Counters of every outcome. Every byte pushed ends up in exactly one of:
/// a delivered frame, bytes_discarded, or the parser's buffer.
struct ParserStats {
  uint32_t frames_v1 = 0;      ///< good v1 frames delivered
  uint32_t frames_v2 = 0;      ///< good v2 frames delivered (signed included)
  uint32_t signed_frames = 0;  ///< of frames_v2, those with a signature
  uint32_t long_payloads = 0;  ///< of those delivered, payload longer than known (extra ignored)
  uint32_t crc_errors = 0;     ///< checksum mismatch
  uint32_t unknown_ids = 0;    ///< message id not in the table (frame skipped)
  uint32_t bad_incompat_flags = 0;  ///< v2 incompat flags other than "signed"
  uint32_t rescan_rejects = 0;      ///< false starts inside an already rejected candidate
  // Refused by the signing check (only with set_signing; see signing.hpp).
  uint32_t bad_signatures = 0;        ///< signature does not match the key
  uint32_t replayed_timestamps = 0;   ///< timestamp not above the stream's last one
  uint32_t old_timestamps = 0;        ///< new stream more than one minute behind local time
  uint32_t signing_streams_full = 0;  ///< new stream, but the stream table is full
  uint32_t unsigned_refused = 0;      ///< unsigned frame the policy does not accept
  uint32_t unsigned_accepted = 0;     ///< delivered unauthenticated by the policy's list
  uint64_t bytes_in = 0;              ///< bytes pushed
  uint64_t bytes_discarded = 0;       ///< bytes that belong to no delivered frame

  uint32_t frames() const { return frames_v1 + frames_v2; }
  uint32_t signing_refused() const {
    return bad_signatures + replayed_timestamps + old_timestamps + signing_streams_full +
           unsigned_refused;
  }
  uint32_t rejected() const {
    return crc_errors + unknown_ids + bad_incompat_flags + rescan_rejects + signing_refused();
  }
};

class FrameParser {
 public:
  explicit FrameParser(MessageTable table) : table_(table) {}

  /// Feeds one byte. Returns the frame it completes, or nullptr. The frame
  /// stays valid until the next call to push(), poll() or reset(). After a
  /// frame, call poll() until it returns nullptr: a rejected candidate can
  /// leave bytes that hold further complete frames.
  const Frame* push(uint8_t byte) {
    if (end_ == kBufferSize) make_room();
    // Locals first: the byte store may alias every member.
    const uint16_t end = end_;
    const uint16_t pos = pos_;
    const uint16_t head = head_;
    const uint16_t need = need_;
    buf_[end] = byte;
    end_ = static_cast<uint16_t>(end + 1);
    // Fast path: inside a frame whose header is checked, nothing to rescan.
    if (pos == end && need != 0 && end + 1 - head < need) {
      pos_ = end_;
      return nullptr;
    }
    return process();
  }

  /// The next frame in bytes already pushed, or nullptr.
  const Frame* poll() { return process(); }

  /// Feeds n bytes and calls on_frame(const Frame&) for every frame. Same
  /// result as push() per byte, but once a candidate has started, the bytes
  /// up to the end of its header and then up to the end of the frame are
  /// copied in one go, so that only three bytes per frame take the
  /// byte-at-a-time path.
  template <class F>
  void feed(const uint8_t* data, size_t n, F&& on_frame) {
    size_t i = 0;
    while (i < n) {
      if (pos_ == end_ && end_ > head_) {
        // A candidate has started and nothing is pending. Copy all but the
        // last byte of its header (or of the frame, once the header is
        // checked); push() then takes that byte and does the checks.
        const size_t header = buf_[head_] == kStxV2 ? kV2HeaderLength : kV1HeaderLength;
        const size_t until = need_ != 0 ? need_ : header;
        const long missing = static_cast<long>(head_ + until) - static_cast<long>(end_);
        if (missing > 1) {
          const size_t rest = static_cast<size_t>(missing - 1);
          const size_t take = rest < n - i ? rest : n - i;
          // The live bytes are one partial frame: after compact() there is
          // room for the rest of it.
          if (end_ + take > kBufferSize) compact();
          std::memcpy(buf_ + end_, data + i, take);
          end_ = static_cast<uint16_t>(end_ + take);
          pos_ = end_;
          i += take;
          continue;
        }
      }
      for (const Frame* f = push(data[i++]); f != nullptr; f = poll())
        on_frame(*f);
    }
  }

  /// The counters (bytes_in is brought up to date by this call).
  const ParserStats& stats() const {
    stats_.bytes_in = base_ + end_;
    return stats_;
  }

  /// Drops buffered bytes (counted as discarded) and starts over.
  void reset();

  /// Verifies signatures and applies the unsigned policy of signing from now
  /// on (nullptr: accept every frame, signatures unchecked). The object is
  /// not owned; it is usually shared with the endpoint's Encoder, so that
  /// the timestamps it sends follow those it receives.
  void set_signing(Signing* signing) { signing_ = signing; }
  Signing* signing() const { return signing_; }

 private:
  // Twice a maximal frame: a candidate plus bytes left to rescan.
  static constexpr size_t kBufferSize = 2 * kMaxFrameLength + 8;

  const Frame* process();
  bool check_header();
  const Frame* finish();
  void reject(uint32_t& counter);
  bool authenticate(const uint8_t* h, Frame& f);
  void refuse(uint32_t& counter);
  void compact();
  void make_room();

  MessageTable table_;
  Signing* signing_ = nullptr;
  const MessageInfo* info_ = nullptr;  // of the current candidate, once its header is in
  uint16_t head_ = 0;                  // first byte of the current candidate
  uint16_t pos_ = 0;                   // next byte to examine
  uint16_t end_ = 0;                   // bytes held
  uint16_t need_ = 0;                  // total candidate length once the header is in, else 0
  uint64_t base_ = 0;                  // stream offset of buf_[0]; bytes in = base_ + end_
  uint64_t shadow_end_ = 0;    // stream offset where the last rejected candidate claimed to end
  mutable ParserStats stats_;  // bytes_in is derived, set by stats()
  Frame frame_;
  uint8_t buf_[kBufferSize];
};

/// Decodes a frame into message type M, or nullopt if it is another message.
template <class M>
std::optional<M> decode(const Frame& frame) {
  if (frame.msgid != M::kId) return std::nullopt;
  return M::unpack(frame.payload);
}

}  // namespace perch::mav
