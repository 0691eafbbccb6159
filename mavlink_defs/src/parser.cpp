// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mavlink/parser.hpp"

#include <cstring>

#include "perch/mavlink/crc.hpp"
#include "perch/mavlink/signing.hpp"

namespace perch::mav {

void FrameParser::make_room() {
  compact();
  if (end_ == kBufferSize) {
    // Unreachable by the invariant in compact(); kept so that a broken
    // invariant costs a byte, not memory safety.
    ++stats_.bytes_discarded;
    ++head_;
    if (pos_ < head_) pos_ = head_;
    need_ = 0;
    compact();
  }
}

void FrameParser::reset() {
  stats_.bytes_discarded += end_ - head_;
  base_ += end_;
  head_ = pos_ = end_ = need_ = 0;
  info_ = nullptr;
}

void FrameParser::compact() {
  // Live bytes (a candidate plus bytes to rescan) never exceed two maximal
  // frames, so moving them to the front always frees room.
  const size_t live = end_ - head_;
  std::memmove(buf_, buf_ + head_, live);
  base_ += head_;
  pos_ = static_cast<uint16_t>(pos_ - head_);
  end_ = static_cast<uint16_t>(live);
  head_ = 0;
}

const Frame* FrameParser::process() {
  while (pos_ < end_) {
    const uint8_t byte = buf_[pos_++];
    const size_t have = pos_ - head_;
    if (have == 1) {
      // Looking for the start of a frame.
      if (byte != kStxV2 && byte != kStxV1) {
        head_ = pos_;
        ++stats_.bytes_discarded;
      }
      continue;
    }
    if (need_ == 0) {
      const size_t header = buf_[head_] == kStxV2 ? kV2HeaderLength : kV1HeaderLength;
      if (have == header) check_header();
      continue;
    }
    if (have == need_) {
      if (const Frame* frame = finish()) return frame;
    }
  }
  return nullptr;
}

bool FrameParser::check_header() {
  const uint8_t* h = buf_ + head_;
  const uint8_t length = h[1];
  if (h[0] == kStxV2) {
    const bool is_signed = (h[2] & kIncompatSigned) != 0;
    need_ = static_cast<uint16_t>(kV2HeaderLength + length + kChecksumLength +
                                  (is_signed ? kSignatureLength : 0));
    if ((h[2] & ~kIncompatSigned) != 0) {
      reject(stats_.bad_incompat_flags);
      return false;
    }
    const uint32_t msgid = h[7] | (uint32_t{h[8]} << 8) | (uint32_t{h[9]} << 16);
    info_ = table_.find(msgid);
  } else {
    need_ = static_cast<uint16_t>(kV1HeaderLength + length + kChecksumLength);
    info_ = table_.find(h[5]);
  }
  // Any length is accepted (see the model in parser.hpp): the checksum,
  // which covers the length byte, decides.
  if (info_ == nullptr) {
    reject(stats_.unknown_ids);
    return false;
  }
  return true;
}

const Frame* FrameParser::finish() {
  const uint8_t* h = buf_ + head_;
  const bool v2 = h[0] == kStxV2;
  const size_t header = v2 ? kV2HeaderLength : kV1HeaderLength;
  const uint8_t length = h[1];
  uint16_t crc = crc_accumulate(h + 1, header - 1 + length, kCrcInit);
  crc = crc_accumulate(info_->crc_extra, crc);
  const uint8_t* sum = h + header + length;
  if (crc != (sum[0] | (uint16_t{sum[1]} << 8))) {
    reject(stats_.crc_errors);
    return nullptr;
  }
  Frame& f = frame_;
  f.info = info_;
  f.msgid = info_->id;
  f.payload_length = length;
  if (v2) {
    f.version = 2;
    f.incompat_flags = h[2];
    f.compat_flags = h[3];
    f.sequence = h[4];
    f.system_id = h[5];
    f.component_id = h[6];
    f.is_signed = (h[2] & kIncompatSigned) != 0;
  } else {
    f.version = 1;
    f.incompat_flags = 0;
    f.compat_flags = 0;
    f.sequence = h[2];
    f.system_id = h[3];
    f.component_id = h[4];
    f.is_signed = false;
  }
  if (!authenticate(h, f)) return nullptr;
  // Known fields only: zero-fill a short payload, ignore bytes past the
  // maximum length (extensions this XML does not define).
  const size_t known = length < info_->max_length ? length : info_->max_length;
  std::memcpy(f.payload, h + header, known);
  if (known < info_->max_length) std::memset(f.payload + known, 0, info_->max_length - known);
  if (length > info_->max_length) ++stats_.long_payloads;
  if (v2) {
    ++stats_.frames_v2;
    if (f.is_signed) ++stats_.signed_frames;
  } else {
    ++stats_.frames_v1;
  }
  head_ = pos_;
  need_ = 0;
  info_ = nullptr;
  return &frame_;
}

bool FrameParser::authenticate(const uint8_t* h, Frame& f) {
  f.authenticated = false;
  f.link_id = 0;
  f.signature_timestamp = 0;
  if (f.is_signed) {
    const uint8_t* sig = h + need_ - kSignatureLength;
    f.link_id = sig[0];
    f.signature_timestamp = read_signature_timestamp(sig + 1);
  }
  if (signing_ == nullptr) return true;
  if (f.is_signed) {
    const SignatureCheck check = signing_->verify(h, need_, f.system_id, f.component_id);
    if (check == SignatureCheck::kOk) {
      f.authenticated = true;
      return true;
    }
    // As in the C library and pymavlink: a message the policy accepts
    // unsigned is accepted with a failed signature too (unauthenticated).
    if (signing_->accepts_unsigned(f.msgid)) {
      ++stats_.unsigned_accepted;
      return true;
    }
    switch (check) {
      case SignatureCheck::kBadSignature:
        refuse(stats_.bad_signatures);
        break;
      case SignatureCheck::kReplayed:
        refuse(stats_.replayed_timestamps);
        break;
      case SignatureCheck::kTooOld:
        refuse(stats_.old_timestamps);
        break;
      case SignatureCheck::kStreamsFull:
      case SignatureCheck::kOk:
        refuse(stats_.signing_streams_full);
        break;
    }
    return false;
  }
  if (signing_->accepts_unsigned(f.msgid)) {
    ++stats_.unsigned_accepted;
    return true;
  }
  refuse(stats_.unsigned_refused);
  return false;
}

void FrameParser::refuse(uint32_t& counter) {
  // A well-formed frame refused by the signing check: consumed whole.
  ++counter;
  stats_.bytes_discarded += need_;
  head_ = pos_;
  need_ = 0;
  info_ = nullptr;
}

void FrameParser::reject(uint32_t& counter) {
  const uint64_t at = base_ + head_;
  if (at < shadow_end_) {
    ++stats_.rescan_rejects;
  } else {
    ++counter;
    shadow_end_ = at + need_;
  }
  // Drop only the STX and look again at everything after it.
  ++stats_.bytes_discarded;
  ++head_;
  pos_ = head_;
  need_ = 0;
  info_ = nullptr;
}

}  // namespace perch::mav
