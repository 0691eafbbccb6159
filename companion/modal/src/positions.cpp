// SPDX-License-Identifier: BSD-3-Clause
#include "perch/modal/positions.hpp"

#include "input_file.hpp"

#include <fstream>
#include <nlohmann/json.hpp>

namespace perch::modal {

Result<PositionMap> parse_positions(std::istream& in, const std::string& source) {
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return make_error(source + ": not a JSON object");
  if (!j.contains("format") || j["format"] != "perch-positions v1") {
    return make_error(source + ": key \"format\" must be \"perch-positions v1\"");
  }
  if (!j.contains("positions") || !j["positions"].is_array()) {
    return make_error(source + ": key \"positions\" must be an array");
  }
  PositionMap out;
  for (size_t i = 0; i < j["positions"].size(); ++i) {
    const nlohmann::json& e = j["positions"][i];
    const std::string where = source + ": positions[" + std::to_string(i) + "]";
    if (!e.is_object()) return make_error(where + ": not an object");
    if (!e.contains("location") || !e["location"].is_number_integer() ||
        e["location"].get<int>() < 1) {
      return make_error(where + ": key \"location\" must be an integer >= 1");
    }
    if (!e.contains("pos_along_beam_m") || !e["pos_along_beam_m"].is_number()) {
      return make_error(where + ": key \"pos_along_beam_m\" must be a number");
    }
    const int loc = e["location"].get<int>();
    if (out.count(loc) != 0)
      return make_error(where + ": location " + std::to_string(loc) + " repeated");
    out[loc] = e["pos_along_beam_m"].get<double>();
  }
  return out;
}

Result<PositionMap> load_positions(const std::string& path) {
  std::ifstream in;
  if (auto e = open_input(path, kMaxSmallInputBytes, in)) return *e;
  return parse_positions(in, path);
}

}  // namespace perch::modal
