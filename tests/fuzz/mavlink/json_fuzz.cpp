// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target for the JSON codec of perch-mav (tools/json_codec.hpp).
// The input is used twice:
//   * as one `perch-mav encode` line: parse_encode_line must return an
//     error or a request, never throw or crash; an accepted request is
//     encoded, parsed back, written as JSON by frame_to_json and read again
//     by parse_encode_line, which must give the same payload bytes (NaN
//     aside: null reads back as the quiet NaN);
//   * as the payload of a message chosen by its first byte: its JSON must
//     be accepted back whenever its text fields are ASCII, and give the
//     same JSON again.
// Any violation traps; an escaping exception is a crash to libFuzzer.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "json_codec.hpp"
#include "perch/mavlink/messages.hpp"
#include "perch/mavlink/reflection.hpp"

namespace {

using namespace perch::mav;

void check(bool ok) {
  if (!ok) __builtin_trap();
}

// Payload bytes equal, floats compared as "both NaN or bit-identical".
bool same_payload(const MessageFields& m, const uint8_t* a, const uint8_t* b) {
  for (size_t i = 0; i < m.count; ++i) {
    const FieldInfo& f = m.fields[i];
    const size_t step = field_type_size(f.type);
    const size_t n = f.array_length == 0 ? 1 : f.array_length;
    for (size_t k = 0; k < n; ++k) {
      const uint8_t* x = a + f.offset + k * step;
      const uint8_t* y = b + f.offset + k * step;
      if (f.type == FieldType::kFloat) {
        float fx, fy;
        std::memcpy(&fx, x, 4);
        std::memcpy(&fy, y, 4);
        if (std::isnan(fx) && std::isnan(fy)) continue;
      } else if (f.type == FieldType::kDouble) {
        double dx, dy;
        std::memcpy(&dx, x, 8);
        std::memcpy(&dy, y, 8);
        if (std::isnan(dx) && std::isnan(dy)) continue;
      }
      if (std::memcmp(x, y, step) != 0) return false;
    }
  }
  return true;
}

void check_line(std::string_view line) {
  EncodeRequest req;
  if (parse_encode_line(line, req)) return;  // an error: fine
  check(req.info != nullptr);
  uint8_t frame[kMaxFrameLength];
  const FrameHeader header{req.seq.value_or(0), req.sys.value_or(1), req.comp.value_or(1),
                           req.info->id};
  const size_t n = encode_frame(header, req.info->crc_extra, req.payload, req.info->max_length,
                                frame, sizeof frame);
  check(n != 0);
  Parser parser;
  const Frame* f = nullptr;
  for (size_t i = 0; i < n; ++i)
    f = parser.push(frame[i]);
  check(f != nullptr && f->msgid == req.info->id);
  const std::string text = frame_to_json(*f).dump(-1, ' ', false, Json::error_handler_t::replace);
  EncodeRequest again;
  const auto error = parse_encode_line(text, again);
  const MessageFields* m = find_message_fields(req.info->id);
  // Text fields with bytes that are not UTF-8 come back as U+FFFD, which
  // may not fit: only then may the second parse fail.
  bool ascii = true;
  for (size_t i = 0; i < m->count; ++i) {
    const FieldInfo& fi = m->fields[i];
    if (fi.type != FieldType::kChar || fi.array_length == 0) continue;
    for (size_t k = 0; k < fi.array_length; ++k)
      ascii = ascii && f->payload[fi.offset + k] < 0x80;
  }
  if (!ascii) return;
  check(!error);
  // Strings end at their first NUL in JSON: compare what JSON shows.
  check(frame_to_json(*f)["fields"] == payload_to_json(*m, again.payload));
  bool has_text = false;
  for (size_t i = 0; i < m->count; ++i)
    has_text = has_text || (m->fields[i].type == FieldType::kChar && m->fields[i].array_length);
  if (!has_text) check(same_payload(*m, f->payload, again.payload));
}

void check_payload(const uint8_t* data, size_t size) {
  if (size == 0) return;
  const MessageFields& m =
      kMessageFields[data[0] % (sizeof kMessageFields / sizeof kMessageFields[0])];
  const MessageInfo* info = find_message_info(m.id);
  uint8_t payload[kMaxPayloadLength] = {};
  std::memcpy(payload, data + 1, std::min<size_t>(size - 1, info->max_length));
  const Json fields = payload_to_json(m, payload);
  Json line = Json::object();
  line["msg"] = m.name;
  line["fields"] = fields;
  check_line(line.dump(-1, ' ', false, Json::error_handler_t::replace));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  check_line(std::string_view(reinterpret_cast<const char*>(data), size));
  check_payload(data, size);
  return 0;
}
