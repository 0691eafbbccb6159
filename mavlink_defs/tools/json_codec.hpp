// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// JSON form of MAVLink frames, driven by the generated field tables
// (perch/mavlink/reflection.hpp). Host only (nlohmann-json).
//
//   {"seq":N,"sys":N,"comp":N,"msg":"NAME","fields":{...}}
//
// Field names are exactly the XML names, in XML order; arrays are JSON
// arrays; char arrays are strings (up to the first NUL; bytes that are not
// valid UTF-8 are replaced by U+FFFD); non-finite floats are null.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "perch/mavlink/field_info.hpp"
#include "perch/mavlink/parser.hpp"

namespace perch::mav {

using Json = nlohmann::ordered_json;

/// Field table of a message, by id or by XML name; nullptr if unknown.
const MessageFields* find_message_fields(uint32_t id);
const MessageFields* find_message_fields(std::string_view name);
/// Parser/encoder information of a message; nullptr if unknown.
const MessageInfo* find_message_info(uint32_t id);

/// The fields object of a (zero-filled, max-length) payload.
Json payload_to_json(const MessageFields& message, const uint8_t* payload);

/// The JSON object of one received frame.
Json frame_to_json(const Frame& frame);

/// Fills payload (the message's max length, zeroed first) from a fields
/// object. Missing fields stay zero. Returns an error naming the field, or
/// nullopt on success.
std::optional<std::string> json_to_payload(const MessageFields& message, const Json& fields,
                                           uint8_t* payload);

/// One line of `perch-mav encode` input, checked.
struct EncodeRequest {
  const MessageInfo* info = nullptr;
  std::optional<uint8_t> seq;
  std::optional<uint8_t> sys;
  std::optional<uint8_t> comp;
  uint8_t payload[kMaxPayloadLength] = {};
};

/// Longest `perch-mav encode` line accepted (a line of the largest message
/// with every number written out is a few kilobytes).
inline constexpr size_t kMaxEncodeLineBytes = 65536;
/// Deepest nesting of a line: {line {fields [array]}}.
inline constexpr int kMaxEncodeNesting = 3;

/// Parses and checks one JSON line. On failure returns the problem (naming
/// the key or field; the caller adds the line number). Never throws.
std::optional<std::string> parse_encode_line(std::string_view line, EncodeRequest& out);

}  // namespace perch::mav
