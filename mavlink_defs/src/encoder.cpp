// SPDX-License-Identifier: BSD-3-Clause
#include "perch/mavlink/encoder.hpp"

#include <cstring>

#include "perch/mavlink/crc.hpp"
#include "perch/mavlink/signing.hpp"

namespace perch::mav {

size_t encode_frame(const FrameHeader& header, uint8_t crc_extra, const uint8_t* payload,
                    size_t length, uint8_t* out, size_t capacity, Signing* signing) {
  if (length > kMaxPayloadLength) return 0;
  const bool sign = signing != nullptr && signing->sign_outgoing();
  // v2 truncation: drop trailing zero bytes, but never the first byte.
  while (length > 1 && payload[length - 1] == 0)
    --length;
  const size_t unsigned_total = kV2HeaderLength + length + kChecksumLength;
  const size_t total = unsigned_total + (sign ? kSignatureLength : 0);
  if (capacity < total) return 0;
  out[0] = kStxV2;
  out[1] = static_cast<uint8_t>(length);
  out[2] = sign ? kIncompatSigned : 0;  // incompat flags
  out[3] = 0;                           // compat flags
  out[4] = header.sequence;
  out[5] = header.system_id;
  out[6] = header.component_id;
  out[7] = static_cast<uint8_t>(header.msgid & 0xFFU);
  out[8] = static_cast<uint8_t>((header.msgid >> 8) & 0xFFU);
  out[9] = static_cast<uint8_t>((header.msgid >> 16) & 0xFFU);
  if (length > 0) std::memcpy(out + kV2HeaderLength, payload, length);
  uint16_t crc = crc_accumulate(out + 1, kV2HeaderLength - 1 + length, kCrcInit);
  crc = crc_accumulate(crc_extra, crc);
  out[kV2HeaderLength + length] = static_cast<uint8_t>(crc & 0xFFU);
  out[kV2HeaderLength + length + 1] = static_cast<uint8_t>(crc >> 8);
  if (sign) signing->sign(out, unsigned_total);
  return total;
}

size_t Encoder::encode_payload(uint32_t msgid, uint8_t crc_extra, const uint8_t* payload,
                               size_t length, uint8_t* out, size_t capacity) {
  const FrameHeader header{sequence_, system_id_, component_id_, msgid};
  const size_t n = encode_frame(header, crc_extra, payload, length, out, capacity, signing_);
  if (n != 0) ++sequence_;
  return n;
}

}  // namespace perch::mav
