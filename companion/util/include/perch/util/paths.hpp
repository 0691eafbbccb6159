// SPDX-License-Identifier: BSD-3-Clause
// File paths named inside configuration files: relative ones are taken from
// the folder of the file that names them. Header-only.
#pragma once

#include <string>

namespace perch::util {

// The folder part of `path` ("." for a bare file name).
inline std::string directory_of(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// `path` as named in a file of folder `base_dir`: absolute paths unchanged.
inline std::string resolve_path(const std::string& base_dir, const std::string& path) {
  if (!path.empty() && path[0] == '/') return path;
  return base_dir + "/" + path;
}

}  // namespace perch::util
