// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The parameters the flight controller exposes over MAVLink (PARAM_*), in
// ArduCopter's names and units, and a store that joins several such tables
// (the controller's own and, when hosted, the precision-landing library's).
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace perch::fc {

struct ParamInfo {
  std::string name;  // ≤ 16 characters (PARAM_VALUE.param_id)
  double min, max;
  std::string unit;
  std::string description;
};

enum class ParamSetResult { ok, unknown, out_of_range, not_finite };
std::string_view to_string(ParamSetResult r);

/// A parameter table: names, ranges, getter and setter.
struct ParamSource {
  std::vector<ParamInfo> info;
  std::function<double(size_t)> get;
  std::function<void(size_t, double)> set;  // called only with values in range
};

class ParamStore {
 public:
  void add(ParamSource source);
  size_t size() const { return index_.size(); }
  const ParamInfo& info(size_t i) const;
  double get(size_t i) const;
  std::optional<size_t> find(std::string_view name) const;
  ParamSetResult set(std::string_view name, double value);

 private:
  std::vector<ParamSource> sources_;
  std::vector<std::pair<size_t, size_t>> index_;  // (source, entry)
};

}  // namespace perch::fc
