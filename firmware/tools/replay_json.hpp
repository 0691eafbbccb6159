// SPDX-License-Identifier: BSD-3-Clause
// JSON-lines input of perch-replay (host only, nlohmann-json):
//   {"type":"nav","t_us":N,"q":[w,x,y,z],"vel_ned_mps":[3],"pos_ned_m":[3]
//    [,"gyro_radps":[3]]}
//   {"type":"target","t_us":N[,"capture_us":N],"pos_body_m":[x,y,z]
//    [,"q_pad_body":[w,x,y,z]]}
//   (a target without pos_body_m needs "angle_x_rad","angle_y_rad","distance_m")
#pragma once

#include <string>

#include "replay_core.hpp"

namespace perch::fw::replay {

// False with a message naming the offending key when the line is not a
// valid record.
bool parse_record(const std::string& line, Record* out, std::string* error);

// Writes a record back as a JSON line (fixture generation).
std::string record_to_json(const Record& r);

}  // namespace perch::fw::replay
