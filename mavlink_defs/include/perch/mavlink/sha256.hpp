// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// SHA-256 (FIPS 180-4), for MAVLink 2 message signing. Allocation-free and
// exception-free, so the firmware side can use it: the whole state is the
// object (112 bytes), one 64-byte block is compressed at a time.
//
// Model (FIPS 180-4 sections 5 and 6.2): the message is padded with a 1 bit,
// zeros up to 56 mod 64 bytes and its length in bits as a 64-bit big-endian
// number; each 64-byte block is expanded to 64 words W[t] and mixed into
// the eight working words with the round constants K[t]; the digest is the
// eight state words, big-endian.
#include <cstddef>
#include <cstdint>

namespace perch::mav {

inline constexpr size_t kSha256DigestLength = 32;

class Sha256 {
 public:
  Sha256() { reset(); }

  /// Starts a new message.
  void reset();
  /// Adds n bytes of the message.
  void update(const uint8_t* data, size_t n);
  /// Writes the 32-byte digest and resets for a new message.
  void finish(uint8_t digest[kSha256DigestLength]);

 private:
  void compress(const uint8_t block[64]);

  uint32_t state_[8];
  uint64_t length_bytes_;
  uint8_t block_[64];
  uint8_t block_used_;
};

/// Digest of one message in one call.
void sha256(const uint8_t* data, size_t n, uint8_t digest[kSha256DigestLength]);

}  // namespace perch::mav
