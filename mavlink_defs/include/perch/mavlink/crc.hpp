// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// CRC-16/MCRF4XX, the MAVLink checksum: reflected polynomial 0x1021 (0x8408
// bit-reversed), initial value 0xFFFF, no final XOR. Check value of the ASCII
// string "123456789" is 0x6F91. Table-driven: one lookup per byte; the
// 512-byte table is built at compile time.
#include <cstddef>
#include <cstdint>

namespace perch::mav {

inline constexpr uint16_t kCrcInit = 0xFFFF;

namespace detail {
struct CrcTable {
  uint16_t entry[256];
};

constexpr CrcTable make_crc_table() {
  CrcTable table{};
  for (unsigned i = 0; i < 256; ++i) {
    uint16_t crc = static_cast<uint16_t>(i);
    for (int bit = 0; bit < 8; ++bit) {
      crc = (crc & 1U) ? static_cast<uint16_t>((crc >> 1) ^ 0x8408U)
                       : static_cast<uint16_t>(crc >> 1);
    }
    table.entry[i] = crc;
  }
  return table;
}

inline constexpr CrcTable kCrcTable = make_crc_table();
}  // namespace detail

/// Adds one byte to a running checksum.
constexpr uint16_t crc_accumulate(uint8_t byte, uint16_t crc) {
  return static_cast<uint16_t>((crc >> 8) ^ detail::kCrcTable.entry[(crc ^ byte) & 0xFFU]);
}

/// Adds length bytes to a running checksum.
constexpr uint16_t crc_accumulate(const uint8_t* data, size_t length, uint16_t crc) {
  for (size_t i = 0; i < length; ++i)
    crc = crc_accumulate(data[i], crc);
  return crc;
}

/// Checksum of length bytes from the initial value.
constexpr uint16_t crc16(const uint8_t* data, size_t length) {
  return crc_accumulate(data, length, kCrcInit);
}

}  // namespace perch::mav
