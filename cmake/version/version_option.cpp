// SPDX-License-Identifier: BSD-3-Clause
// --version for every perch-* program, from one place (cmake/PerchVersion.cmake
// adds this file to each of them).
//
// glibc calls the functions of an executable's .init_array with
// (argc, argv, envp) before main() and before the program's own static
// constructors run; when the only argument is --version this prints
// "<program> <version>" and exits 0, so no main() has to handle it and no
// program can forget it. Any other command line is left to main().
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "perch/version.hpp"

namespace {

void print_version_and_exit(int argc, char** argv, char** /*envp*/) {
  if (argc != 2 || argv == nullptr || argv[1] == nullptr ||
      std::strcmp(argv[1], "--version") != 0) {
    return;
  }
  const char* slash = std::strrchr(argv[0], '/');
  std::printf("%s %s\n", slash != nullptr ? slash + 1 : argv[0], perch::kVersion);
  std::fflush(stdout);
  std::exit(0);
}

using InitFunction = void (*)(int, char**, char**);
[[maybe_unused]] __attribute__((section(".init_array"), used)) const InitFunction kVersionHook =
    print_version_and_exit;

}  // namespace
