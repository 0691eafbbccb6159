// SPDX-License-Identifier: BSD-3-Clause
#include "json_codec.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include "perch/mavlink/messages.hpp"
#include "perch/mavlink/reflection.hpp"

namespace perch::mav {
namespace {

const char* type_name(FieldType t) {
  switch (t) {
    case FieldType::kUint8:
      return "uint8_t";
    case FieldType::kInt8:
      return "int8_t";
    case FieldType::kChar:
      return "char";
    case FieldType::kUint16:
      return "uint16_t";
    case FieldType::kInt16:
      return "int16_t";
    case FieldType::kUint32:
      return "uint32_t";
    case FieldType::kInt32:
      return "int32_t";
    case FieldType::kFloat:
      return "float";
    case FieldType::kUint64:
      return "uint64_t";
    case FieldType::kInt64:
      return "int64_t";
    case FieldType::kDouble:
      return "double";
  }
  return "?";
}

template <class T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <class T>
void store(uint8_t* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

Json element_to_json(FieldType t, const uint8_t* p) {
  switch (t) {
    case FieldType::kUint8:
    case FieldType::kChar:
      return load<uint8_t>(p);
    case FieldType::kInt8:
      return load<int8_t>(p);
    case FieldType::kUint16:
      return load<uint16_t>(p);
    case FieldType::kInt16:
      return load<int16_t>(p);
    case FieldType::kUint32:
      return load<uint32_t>(p);
    case FieldType::kInt32:
      return load<int32_t>(p);
    case FieldType::kUint64:
      return load<uint64_t>(p);
    case FieldType::kInt64:
      return load<int64_t>(p);
    case FieldType::kFloat: {
      const float v = load<float>(p);
      return std::isfinite(v) ? Json(static_cast<double>(v)) : Json(nullptr);
    }
    case FieldType::kDouble: {
      const double v = load<double>(p);
      return std::isfinite(v) ? Json(v) : Json(nullptr);
    }
  }
  return nullptr;
}

template <class T>
std::optional<std::string> store_integer(const Json& v, uint8_t* p) {
  using Limits = std::numeric_limits<T>;
  if (v.is_number_unsigned()) {
    const auto u = v.get<uint64_t>();
    if (u > static_cast<uint64_t>(Limits::max())) return "out of range";
    store<T>(p, static_cast<T>(u));
    return std::nullopt;
  }
  if (v.is_number_integer()) {
    const auto s = v.get<int64_t>();
    if (s < static_cast<int64_t>(Limits::min()) ||
        (s > 0 && static_cast<uint64_t>(s) > static_cast<uint64_t>(Limits::max()))) {
      return "out of range";
    }
    store<T>(p, static_cast<T>(s));
    return std::nullopt;
  }
  return "expected an integer";
}

// Stores one element; returns the problem or nullopt.
std::optional<std::string> element_from_json(FieldType t, const Json& v, uint8_t* p) {
  switch (t) {
    case FieldType::kUint8:
    case FieldType::kChar:
      return store_integer<uint8_t>(v, p);
    case FieldType::kInt8:
      return store_integer<int8_t>(v, p);
    case FieldType::kUint16:
      return store_integer<uint16_t>(v, p);
    case FieldType::kInt16:
      return store_integer<int16_t>(v, p);
    case FieldType::kUint32:
      return store_integer<uint32_t>(v, p);
    case FieldType::kInt32:
      return store_integer<int32_t>(v, p);
    case FieldType::kUint64:
      return store_integer<uint64_t>(v, p);
    case FieldType::kInt64:
      return store_integer<int64_t>(v, p);
    case FieldType::kFloat:
    case FieldType::kDouble: {
      double d = 0.0;
      if (v.is_null()) {
        d = std::numeric_limits<double>::quiet_NaN();  // dump writes non-finite values as null
      } else if (v.is_number()) {
        d = v.get<double>();
      } else {
        return "expected a number or null";
      }
      if (t == FieldType::kDouble) {
        store<double>(p, d);
      } else {
        if (std::isfinite(d) &&
            std::fabs(d) > static_cast<double>(std::numeric_limits<float>::max())) {
          return "out of range";
        }
        store<float>(p, static_cast<float>(d));
      }
      return std::nullopt;
    }
  }
  return "unsupported type";
}

std::string describe(const FieldInfo& f) {
  std::string s = type_name(f.type);
  if (f.array_length != 0) s += "[" + std::to_string(f.array_length) + "]";
  return s;
}

// A value as it appears in an error message: its JSON, cut to 40 bytes.
std::string brief(const Json& value) {
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

// "300 is out of range for uint8_t", "expected an integer for uint8_t, got 1.5"
std::string problem(const std::string& error, const std::string& type, const Json& value) {
  if (error == "out of range") return brief(value) + " is out of range for " + type;
  return error + " for " + type + ", got " + brief(value);
}

std::optional<uint8_t> small_int(const Json& v) {
  if (!v.is_number_integer()) return std::nullopt;  // true for unsigned too
  const auto s = v.get<int64_t>();
  if (s < 0 || s > 255) return std::nullopt;
  return static_cast<uint8_t>(s);
}

}  // namespace

const MessageFields* find_message_fields(uint32_t id) {
  for (const MessageFields& m : kMessageFields) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

const MessageFields* find_message_fields(std::string_view name) {
  for (const MessageFields& m : kMessageFields) {
    if (name == m.name) return &m;
  }
  return nullptr;
}

const MessageInfo* find_message_info(uint32_t id) {
  return kMessageTable.find(id);
}

Json payload_to_json(const MessageFields& message, const uint8_t* payload) {
  Json fields = Json::object();
  for (size_t i = 0; i < message.count; ++i) {
    const FieldInfo& f = message.fields[i];
    const uint8_t* p = payload + f.offset;
    if (f.type == FieldType::kChar && f.array_length != 0) {
      const void* nul = std::memchr(p, 0, f.array_length);
      const size_t n =
          nul ? static_cast<size_t>(static_cast<const uint8_t*>(nul) - p) : f.array_length;
      fields[f.name] = std::string(reinterpret_cast<const char*>(p), n);
    } else if (f.array_length != 0) {
      Json array = Json::array();
      const size_t step = field_type_size(f.type);
      for (size_t k = 0; k < f.array_length; ++k)
        array.push_back(element_to_json(f.type, p + k * step));
      fields[f.name] = std::move(array);
    } else {
      fields[f.name] = element_to_json(f.type, p);
    }
  }
  return fields;
}

Json frame_to_json(const Frame& frame) {
  Json out = Json::object();
  out["seq"] = frame.sequence;
  out["sys"] = frame.system_id;
  out["comp"] = frame.component_id;
  const MessageFields* message = find_message_fields(frame.msgid);
  out["msg"] = message ? message->name : "UNKNOWN";
  out["fields"] = message ? payload_to_json(*message, frame.payload) : Json::object();
  return out;
}

std::optional<std::string> json_to_payload(const MessageFields& message, const Json& fields,
                                           uint8_t* payload) {
  const MessageInfo* info = find_message_info(message.id);
  std::memset(payload, 0, info ? info->max_length : kMaxPayloadLength);
  // Fields left out take their default: 0, or the dialect's version for
  // HEARTBEAT.mavlink_version (what pymavlink and the C library write).
  for (size_t i = 0; i < message.count; ++i) {
    const FieldInfo& f = message.fields[i];
    if (f.default_value != 0 && f.array_length == 0 && field_type_size(f.type) == 1)
      payload[f.offset] = f.default_value;
  }
  if (!fields.is_object()) return std::string("\"fields\" must be an object");
  for (const auto& [name, value] : fields.items()) {
    const FieldInfo* f = nullptr;
    for (size_t i = 0; i < message.count; ++i) {
      if (name == message.fields[i].name) f = &message.fields[i];
    }
    const std::string where = "field '" + name + "' of " + message.name;
    if (f == nullptr) return where + ": no such field";
    uint8_t* p = payload + f->offset;
    if (f->type == FieldType::kChar && f->array_length != 0) {
      if (!value.is_string())
        return where + ": expected a string for " + describe(*f) + ", got " + brief(value);
      const auto& s = value.get_ref<const std::string&>();
      if (s.size() > f->array_length) {
        return where + ": string of " + std::to_string(s.size()) + " bytes is longer than " +
               std::to_string(f->array_length);
      }
      std::memcpy(p, s.data(), s.size());
    } else if (f->array_length != 0) {
      if (!value.is_array())
        return where + ": expected an array for " + describe(*f) + ", got " + brief(value);
      if (value.size() > f->array_length) {
        return where + ": array of " + std::to_string(value.size()) + " elements is longer than " +
               std::to_string(f->array_length);
      }
      const size_t step = field_type_size(f->type);
      for (size_t k = 0; k < value.size(); ++k) {
        if (auto err = element_from_json(f->type, value[k], p + k * step)) {
          return "field '" + name + "[" + std::to_string(k) + "]' of " + message.name + ": " +
                 problem(*err, type_name(f->type), value[k]);
        }
      }
    } else if (auto err = element_from_json(f->type, value, p)) {
      return where + ": " + problem(*err, describe(*f), value);
    }
  }
  return std::nullopt;
}

std::optional<std::string> parse_encode_line(std::string_view line, EncodeRequest& out) {
  if (line.size() > kMaxEncodeLineBytes) {
    return "line of " + std::to_string(line.size()) + " bytes is longer than the limit of " +
           std::to_string(kMaxEncodeLineBytes);
  }
  // Where the parser is, so that a number that overflows a double (which
  // nlohmann::json reports as out_of_range, not as a parse error) can be
  // named by its key; and values nested deeper than any message needs are
  // dropped as they are parsed, so nothing recursive ever meets them.
  std::string top_key;
  std::string field_key;
  bool too_deep = false;
  const auto track = [&](int depth, Json::parse_event_t event, Json& parsed) {
    if (event == Json::parse_event_t::key) {
      if (depth == 1) {
        top_key = parsed.get<std::string>();
        field_key.clear();
      } else if (depth == 2) {
        field_key = parsed.get<std::string>();
      }
    }
    if (depth >= kMaxEncodeNesting &&
        (event == Json::parse_event_t::object_start || event == Json::parse_event_t::array_start)) {
      too_deep = true;
      return false;
    }
    return true;
  };
  Json j;
  try {
    j = Json::parse(line, track);
  } catch (const Json::parse_error& e) {
    return std::string("invalid JSON: ") + e.what();
  } catch (const Json::exception& e) {
    // 406: a number too large for a double, e.g. 1e400.
    std::string where = top_key == "fields" && !field_key.empty() ? "field '" + field_key + "'"
                        : !top_key.empty()                        ? "key '" + top_key + "'"
                                                                  : std::string("value");
    if (e.id == 406)
      return where + ": number out of range (beyond +-1.8e308, the range of a double)";
    return where + ": " + e.what();
  }
  if (too_deep) {
    return "values nested more than " + std::to_string(kMaxEncodeNesting) +
           " levels deep (no MAVLink field needs that)";
  }
  if (!j.is_object()) return std::string("expected a JSON object");
  for (const auto& [key, value] : j.items()) {
    if (key != "seq" && key != "sys" && key != "comp" && key != "msg" && key != "fields") {
      return "unknown key '" + key + "' (expected seq, sys, comp, msg, fields)";
    }
    if (key == "seq" || key == "sys" || key == "comp") {
      const auto v = small_int(value);
      if (!v) return "key '" + key + "': expected an integer 0..255, got " + brief(value);
      (key == "seq" ? out.seq : key == "sys" ? out.sys : out.comp) = *v;
    }
  }
  if (!j.contains("msg")) return std::string("missing key 'msg'");
  if (!j["msg"].is_string()) return "key 'msg': expected a message name, got " + brief(j["msg"]);
  const auto& name = j["msg"].get_ref<const std::string&>();
  const MessageFields* message = find_message_fields(name);
  if (message == nullptr) {
    return "key 'msg': unknown message '" + (name.size() > 40 ? name.substr(0, 37) + "..." : name) +
           "'";
  }
  out.info = find_message_info(message->id);
  return json_to_payload(*message, j.contains("fields") ? j["fields"] : Json::object(),
                         out.payload);
}

}  // namespace perch::mav
