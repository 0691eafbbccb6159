// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Wire-level constants and the little-endian field access used by the
// generated pack/unpack functions. MAVLink payloads are little-endian; the
// targets perch supports (x86-64, AArch64, Cortex-M) are little-endian, so a
// field is a memcpy (which also keeps NaN payloads bit-exact).
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "perch::mav assumes a little-endian target"
#endif

namespace perch::mav {

inline constexpr uint8_t kStxV1 = 0xFE;
inline constexpr uint8_t kStxV2 = 0xFD;
inline constexpr uint8_t kIncompatSigned = 0x01;  ///< the only incompat flag defined
inline constexpr size_t kV1HeaderLength = 6;      ///< STX len seq sys comp msgid
inline constexpr size_t kV2HeaderLength = 10;     ///< STX len incompat compat seq sys comp msgid[3]
inline constexpr size_t kChecksumLength = 2;
inline constexpr size_t kSignatureLength = 13;  ///< link id, 48-bit timestamp, 48-bit signature
inline constexpr size_t kMaxPayloadLength = 255;
/// Longest v2 frame: header, payload, checksum, signature.
inline constexpr size_t kMaxFrameLength =
    kV2HeaderLength + kMaxPayloadLength + kChecksumLength + kSignatureLength;
/// Longest unsigned frame.
inline constexpr size_t kMaxUnsignedFrameLength =
    kV2HeaderLength + kMaxPayloadLength + kChecksumLength;

/// What the parser and encoder need to know of one message type.
struct MessageInfo {
  uint32_t id;
  uint8_t crc_extra;
  uint8_t min_length;  ///< payload bytes without extension fields (the v1 length)
  uint8_t max_length;  ///< payload bytes with all fields
  const char* name;    ///< as in the XML, e.g. "LANDING_TARGET"
};

/// A set of message types, sorted by id.
struct MessageTable {
  const MessageInfo* entries;
  size_t count;

  /// The entry for id, or nullptr (binary search).
  constexpr const MessageInfo* find(uint32_t id) const {
    size_t lo = 0;
    size_t hi = count;
    while (lo < hi) {
      const size_t mid = lo + (hi - lo) / 2;
      if (entries[mid].id < id) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    return (lo < count && entries[lo].id == id) ? &entries[lo] : nullptr;
  }
};

namespace detail {
template <class T>
inline void put(uint8_t* p, const T& v) {
  std::memcpy(p, &v, sizeof(T));
}
template <class T, size_t N>
inline void put_array(uint8_t* p, const std::array<T, N>& v) {
  std::memcpy(p, v.data(), sizeof(T) * N);
}
template <class T>
inline void get(const uint8_t* p, T& v) {
  std::memcpy(&v, p, sizeof(T));
}
template <class T, size_t N>
inline void get_array(const uint8_t* p, std::array<T, N>& v) {
  std::memcpy(v.data(), p, sizeof(T) * N);
}
}  // namespace detail

}  // namespace perch::mav
