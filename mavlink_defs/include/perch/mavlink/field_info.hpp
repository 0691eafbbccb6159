// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Field reflection: the shape of each message's payload, for tools that
// convert payloads to and from text (perch-mav). The tables themselves are
// generated into perch/mavlink/reflection.hpp.
#include <cstddef>
#include <cstdint>

namespace perch::mav {

enum class FieldType : uint8_t {
  kUint8,
  kInt8,
  kChar,
  kUint16,
  kInt16,
  kUint32,
  kInt32,
  kFloat,
  kUint64,
  kInt64,
  kDouble,
};

/// Size in bytes of one element of type t.
constexpr size_t field_type_size(FieldType t) {
  switch (t) {
    case FieldType::kUint8:
    case FieldType::kInt8:
    case FieldType::kChar:
      return 1;
    case FieldType::kUint16:
    case FieldType::kInt16:
      return 2;
    case FieldType::kUint32:
    case FieldType::kInt32:
    case FieldType::kFloat:
      return 4;
    case FieldType::kUint64:
    case FieldType::kInt64:
    case FieldType::kDouble:
      return 8;
  }
  return 0;
}

struct FieldInfo {
  const char* name;       ///< as in the XML
  FieldType type;         ///< element type
  uint8_t array_length;   ///< 0 for a scalar
  uint8_t offset;         ///< byte offset in the payload (wire order)
  bool extension;         ///< after <extensions/>
  const char* units;      ///< "" when none
  const char* enum_name;  ///< nullptr when none
  /// Value of a field left out of a JSON payload: the dialect's <version>
  /// for HEARTBEAT.mavlink_version (as the reference encoders write it), 0
  /// for every other field.
  uint8_t default_value;
};

struct MessageFields {
  uint32_t id;
  const char* name;
  const FieldInfo* fields;  ///< in XML order
  size_t count;
};

}  // namespace perch::mav
