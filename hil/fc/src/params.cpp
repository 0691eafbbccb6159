// SPDX-License-Identifier: BSD-3-Clause
#include "perch/fc/params.hpp"

#include <cmath>

namespace perch::fc {

std::string_view to_string(ParamSetResult r) {
  switch (r) {
    case ParamSetResult::ok:
      return "ok";
    case ParamSetResult::unknown:
      return "unknown parameter";
    case ParamSetResult::out_of_range:
      return "out of range";
    case ParamSetResult::not_finite:
      return "not finite";
  }
  return "?";
}

void ParamStore::add(ParamSource source) {
  const size_t s = sources_.size();
  for (size_t i = 0; i < source.info.size(); ++i)
    index_.emplace_back(s, i);
  sources_.push_back(std::move(source));
}

const ParamInfo& ParamStore::info(size_t i) const {
  return sources_[index_[i].first].info[index_[i].second];
}

double ParamStore::get(size_t i) const {
  return sources_[index_[i].first].get(index_[i].second);
}

std::optional<size_t> ParamStore::find(std::string_view name) const {
  for (size_t i = 0; i < index_.size(); ++i)
    if (info(i).name == name) return i;
  return std::nullopt;
}

ParamSetResult ParamStore::set(std::string_view name, double value) {
  const auto i = find(name);
  if (!i) return ParamSetResult::unknown;
  if (!std::isfinite(value)) return ParamSetResult::not_finite;
  const ParamInfo& p = info(*i);
  if (value < p.min || value > p.max) return ParamSetResult::out_of_range;
  sources_[index_[*i].first].set(index_[*i].second, value);
  return ParamSetResult::ok;
}

}  // namespace perch::fc
