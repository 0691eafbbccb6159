// SPDX-License-Identifier: BSD-3-Clause
// Opening perch-modal's input files: each kind has a size cap, checked
// before anything is read (every input file has one: issue 16), and the
// error names the file.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>

#include "perch/modal/result.hpp"

namespace perch::modal {

// A beam record: 600 s at 1 kHz of 64 channels is about 0.4 GiB of text.
inline constexpr std::uintmax_t kMaxRecordBytes = std::uintmax_t{1} << 30;
// Positions, mode priors and mission logs: a few kB to a few MB.
inline constexpr std::uintmax_t kMaxSmallInputBytes = std::uintmax_t{256} << 20;

// An error when `path` cannot be opened or is larger than `max_bytes`.
inline std::optional<Error> open_input(const std::string& path, std::uintmax_t max_bytes,
                                       std::ifstream& in) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > max_bytes) {
    return make_error(path + ": " + std::to_string(bytes) + " bytes, more than the " +
                      std::to_string(max_bytes >> 20) + " MiB such a file may have");
  }
  in.open(path);
  if (!in) return make_error(path + ": cannot open");
  return std::nullopt;
}

}  // namespace perch::modal
