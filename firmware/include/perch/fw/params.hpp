// SPDX-License-Identifier: BSD-3-Clause
// The firmware's parameters. The table is params_table.inc, one line per
// tunable (id, name, unit, default, range, description), expanded here into
// ParamId and in params.cpp into the ParamInfo array. It is the single source
// for the code, the MAVLink PARAM_* service of a host flight controller and
// firmware/README.md (written by perch-fw-params-md; a test keeps it in sync).
//
// Names follow ArduPilot: upper case, at most 16 characters (MAVLink
// param_id), prefix PLND_. Values are floats on the wire; integer and boolean
// parameters must hold whole numbers, which `set` checks.
#pragma once

#include <cstddef>
#include <cstdint>

namespace perch::fw {

// One id per entry of params_table.inc, in its order.
enum class ParamId : uint8_t {
#define PERCH_FW_PARAM(id, ...) id,
#include "perch/fw/params_table.inc"
#undef PERCH_FW_PARAM
  kCount
};

constexpr size_t kParamCount = static_cast<size_t>(ParamId::kCount);
constexpr size_t kParamNameMax = 16;  // MAVLink PARAM_VALUE.param_id

enum class ParamType : uint8_t { kFloat, kInt, kBool };

struct ParamInfo {
  ParamId id;
  const char* name;
  const char* unit;
  ParamType type;
  float default_value;
  float min_value;
  float max_value;
  const char* description;
};

// Estimator variants (PLND_EST_MODE).
enum class EstimatorMode : uint8_t { kFull = 0, kFixedLag = 1, kOnArrival = 2 };
// NIS gate (PLND_GATE_MODE).
enum class GateMode : uint8_t { kJoint = 0, kPerAxis = 1 };
// Final action of the target-lost policy (PLND_FAILSAFE).
enum class FailsafeAction : uint8_t { kHold = 0, kLand = 1 };

enum class ParamError : uint8_t {
  kOk,
  kUnknownName,
  kBadIndex,
  kNotFinite,
  kBelowMin,
  kAboveMax,
  kNotWhole,
};
const char* to_string(ParamError e);

// The table, ordered by ParamId (checked at compile time in params.cpp).
const ParamInfo& param_info(ParamId id);
// nullptr when index >= kParamCount.
const ParamInfo* param_info_at(size_t index);
// Looks a name up; false when unknown. `name` need not be NUL-terminated
// after kParamNameMax characters (MAVLink param_id).
bool find_param(const char* name, ParamId* out);

// Former names of the table's parameters, which read like ArduPilot's
// (whose PLND_YAW_ALIGN is the sensor's yaw in cdeg, and PLND_LAG the
// sensor's lag): a host that meets one refuses it and names the new one.
// Header-only, so the flight image carries none of it.
struct ParamRename {
  const char* old_name;
  const char* new_name;
};
inline constexpr ParamRename kRenamedParams[] = {
    {"PLND_YAW_ALIGN", "PLND_YAW_TO_PAD"},
    {"PLND_LAG_S", "PLND_FIXED_LAG_S"},
};
// The name that replaced `name` (NUL-terminated), or nullptr when it is not
// a former name.
constexpr const char* renamed_param(const char* name) {
  for (const ParamRename& r : kRenamedParams) {
    size_t k = 0;
    while (r.old_name[k] != '\0' && r.old_name[k] == name[k])
      ++k;
    if (r.old_name[k] == '\0' && name[k] == '\0') return r.new_name;
  }
  return nullptr;
}

// The current values, initialised to the defaults. Plain data: copying it is
// how a host snapshots or restores a configuration.
class ParamSet {
 public:
  ParamSet();

  float get(ParamId id) const { return values_[static_cast<size_t>(id)]; }
  int get_int(ParamId id) const { return static_cast<int>(get(id)); }
  bool get_bool(ParamId id) const { return get(id) != 0.0f; }

  // Refuses (and leaves the value unchanged) when out of range, not finite, or
  // not a whole number for integer/boolean parameters.
  ParamError set(ParamId id, float value);
  ParamError set(const char* name, float value);
  ParamError set_at(size_t index, float value);
  // Checks without changing anything.
  static ParamError validate(ParamId id, float value);

 private:
  float values_[kParamCount];
};

}  // namespace perch::fw
