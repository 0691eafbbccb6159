// SPDX-License-Identifier: BSD-3-Clause
// The parameter table and its validating setter.
#include "perch/fw/params.hpp"

#include <cmath>

namespace perch::fw {
namespace {

constexpr ParamInfo kTable[] = {
#define PERCH_FW_PARAM(id, name, unit, type, default_value, min_value, max_value, description) \
  {ParamId::id, name, unit, ParamType::type, default_value, min_value, max_value, description},
#include "perch/fw/params_table.inc"
#undef PERCH_FW_PARAM
};

constexpr size_t name_length(const char* s) {
  size_t n = 0;
  while (s[n] != '\0')
    ++n;
  return n;
}

constexpr bool table_is_consistent() {
  if (sizeof(kTable) / sizeof(kTable[0]) != kParamCount) return false;
  for (size_t i = 0; i < kParamCount; ++i) {
    const ParamInfo& p = kTable[i];
    if (static_cast<size_t>(p.id) != i) return false;
    const size_t len = name_length(p.name);
    if (len == 0 || len > kParamNameMax) return false;
    if (!(p.min_value <= p.default_value && p.default_value <= p.max_value)) return false;
  }
  return true;
}
static_assert(table_is_consistent(),
              "parameter table: order must follow ParamId, names 1..16 characters, defaults in "
              "range");

}  // namespace

const char* to_string(ParamError e) {
  switch (e) {
    case ParamError::kOk:
      return "ok";
    case ParamError::kUnknownName:
      return "unknown parameter name";
    case ParamError::kBadIndex:
      return "parameter index out of range";
    case ParamError::kNotFinite:
      return "value is not finite";
    case ParamError::kBelowMin:
      return "value below minimum";
    case ParamError::kAboveMax:
      return "value above maximum";
    case ParamError::kNotWhole:
      return "integer parameter needs a whole number";
  }
  return "?";
}

const ParamInfo& param_info(ParamId id) {
  return kTable[static_cast<size_t>(id)];
}

const ParamInfo* param_info_at(size_t index) {
  return index < kParamCount ? &kTable[index] : nullptr;
}

bool find_param(const char* name, ParamId* out) {
  for (size_t i = 0; i < kParamCount; ++i) {
    const char* a = kTable[i].name;
    size_t k = 0;
    while (k < kParamNameMax && a[k] != '\0' && a[k] == name[k])
      ++k;
    const bool table_ended = k == kParamNameMax || a[k] == '\0';
    const bool name_ended = k == kParamNameMax || name[k] == '\0';
    if (table_ended && name_ended) {
      *out = kTable[i].id;
      return true;
    }
  }
  return false;
}

ParamSet::ParamSet() {
  for (size_t i = 0; i < kParamCount; ++i)
    values_[i] = kTable[i].default_value;
}

ParamError ParamSet::validate(ParamId id, float value) {
  const ParamInfo& p = param_info(id);
  if (!std::isfinite(value)) return ParamError::kNotFinite;
  if (value < p.min_value) return ParamError::kBelowMin;
  if (value > p.max_value) return ParamError::kAboveMax;
  if (p.type != ParamType::kFloat && std::floor(value) != value) return ParamError::kNotWhole;
  return ParamError::kOk;
}

ParamError ParamSet::set(ParamId id, float value) {
  const ParamError e = validate(id, value);
  if (e == ParamError::kOk) values_[static_cast<size_t>(id)] = value;
  return e;
}

ParamError ParamSet::set(const char* name, float value) {
  ParamId id{};
  if (!find_param(name, &id)) return ParamError::kUnknownName;
  return set(id, value);
}

ParamError ParamSet::set_at(size_t index, float value) {
  if (index >= kParamCount) return ParamError::kBadIndex;
  return set(static_cast<ParamId>(index), value);
}

}  // namespace perch::fw
