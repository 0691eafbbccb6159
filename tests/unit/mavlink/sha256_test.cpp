// SPDX-License-Identifier: BSD-3-Clause
// SHA-256 against the FIPS 180-4 example vectors (NIST's "SHA256.pdf",
// "SHA2_Additional.pdf"), padding boundaries, and incremental updates split
// at every point.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "perch/mavlink/sha256.hpp"

namespace perch::mav {
namespace {

std::string hex(const uint8_t* d, size_t n) {
  std::string out;
  char b[3];
  for (size_t i = 0; i < n; ++i) {
    std::snprintf(b, sizeof b, "%02x", d[i]);
    out += b;
  }
  return out;
}

std::string digest_of(const std::string& m) {
  uint8_t d[kSha256DigestLength];
  sha256(reinterpret_cast<const uint8_t*>(m.data()), m.size(), d);
  return hex(d, sizeof d);
}

TEST(Sha256, Fips180ExampleVectors) {
  EXPECT_EQ(digest_of("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(digest_of(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  // 448 bits: the padding needs a second block.
  EXPECT_EQ(digest_of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // 896 bits.
  EXPECT_EQ(digest_of("abcdefghbcdefghicdefghijdefghijkefghijklfghijklmghijklmnhijklmno"
                      "ijklmnopjklmnopqklmnopqrlmnopqrsmnopqrstnopqrstu"),
            "cf5b16a778af8380036ce59e7b0492370b249b11e8f07a51afac45037afee9d1");
}

TEST(Sha256, OneMillionTimesA) {
  // Fed in odd-sized pieces so that most updates straddle a block.
  const std::string piece(997, 'a');
  Sha256 h;
  size_t fed = 0;
  while (fed < 1000000) {
    const size_t n = std::min(piece.size(), 1000000 - fed);
    h.update(reinterpret_cast<const uint8_t*>(piece.data()), n);
    fed += n;
  }
  uint8_t d[kSha256DigestLength];
  h.finish(d);
  EXPECT_EQ(hex(d, sizeof d), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, PaddingBoundaries) {
  // Message byte i = (7 i + 1) mod 256; digests from Python's hashlib:
  //   hashlib.sha256(bytes((i * 7 + 1) & 255 for i in range(n))).hexdigest()
  const struct {
    size_t n;
    const char* digest;
  } cases[] = {
      {55, "16fa57a0a3423a715d594516339f36189d6b5f93754a9714fef202616a9fabfe"},
      {56, "c37b44e5f1b18554b36966f4f8e08bfbf3164c4b6c10374d12d89850892073c5"},
      {63, "bbba992d2c85af960fb2987a1fd05e0aa82a3db3c740dd8982a9e273b75e36a3"},
      {64, "66bd4633ed6f71c4ecfa4763bf7ba1c8ec7612de9aa6c0578a7b675207c71e0b"},
      {65, "9f7dc47107b750a1f3d35db5d9547f24ef40da5b731b9540d4f43710a154f6c9"},
      {119, "a3ed307b730fa77c07531300c6e4a282330011d4d4caf6bb7b63ae05950f4b66"},
      {120, "8e3b15d9fea7472655aa069620b7f8c2e55ee1499f763200a7515fe826e99d20"},
  };
  for (const auto& c : cases) {
    std::vector<uint8_t> m(c.n);
    for (size_t i = 0; i < c.n; ++i)
      m[i] = static_cast<uint8_t>(i * 7 + 1);
    uint8_t d[kSha256DigestLength];
    sha256(m.data(), m.size(), d);
    EXPECT_EQ(hex(d, sizeof d), c.digest) << c.n << " bytes";
  }
}

TEST(Sha256, EverySplitGivesTheOneShotDigestAndFinishResets) {
  std::vector<uint8_t> m(300);
  for (size_t i = 0; i < m.size(); ++i)
    m[i] = static_cast<uint8_t>(i * 131 + 17);
  for (size_t n : {size_t{0}, size_t{1}, size_t{64}, size_t{130}, size_t{300}}) {
    uint8_t whole[kSha256DigestLength];
    sha256(m.data(), n, whole);
    Sha256 h;
    for (size_t a = 0; a <= n; ++a) {
      for (size_t b = a; b <= n; b += 13) {
        h.update(m.data(), a);
        h.update(m.data() + a, b - a);
        h.update(m.data() + b, n - b);
        uint8_t d[kSha256DigestLength];
        h.finish(d);  // also starts the next message
        ASSERT_EQ(hex(d, sizeof d), hex(whole, sizeof whole)) << n << " " << a << " " << b;
      }
    }
  }
}

}  // namespace
}  // namespace perch::mav
