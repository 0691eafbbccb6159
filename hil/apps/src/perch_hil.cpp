// SPDX-License-Identifier: BSD-3-Clause
// perch-hil: git-style dispatcher. `perch-hil SUB ARGS...` executes
// `perch-hil-SUB ARGS...` found next to this program; `perch-hil --help`
// lists the subcommands present there.
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

fs::path self_dir(const char* argv0) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) return exe.parent_path();
  return fs::absolute(argv0).parent_path();
}

std::set<std::string> subcommands(const fs::path& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("perch-hil-", 0) == 0 && ::access(e.path().c_str(), X_OK) == 0 &&
        name.find('.') == std::string::npos)
      out.insert(name.substr(10));
  }
  return out;
}

int usage(const fs::path& dir, FILE* f) {
  std::fprintf(f, "usage: perch-hil SUBCOMMAND [ARGS...]\n\nsubcommands (in %s):\n", dir.c_str());
  for (const std::string& s : subcommands(dir))
    std::fprintf(f, "  %s\n", s.c_str());
  std::fprintf(f, "\n`perch-hil SUBCOMMAND --help` describes each.\n");
  return f == stdout ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path dir = self_dir(argv[0]);
  if (argc < 2) return usage(dir, stderr);
  const std::string sub = argv[1];
  if (sub == "--help" || sub == "-h" || sub == "help") return usage(dir, stdout);
  if (sub.empty() || sub[0] == '-' || sub.find('/') != std::string::npos) {
    std::fprintf(stderr, "perch-hil: bad subcommand '%s'\n", sub.c_str());
    return usage(dir, stderr);
  }
  const fs::path prog = dir / ("perch-hil-" + sub);
  if (::access(prog.c_str(), X_OK) != 0) {
    std::fprintf(stderr, "perch-hil: unknown subcommand '%s' (no %s)\n", sub.c_str(), prog.c_str());
    return usage(dir, stderr);
  }
  std::vector<char*> args;
  std::string name = prog.filename().string();
  args.push_back(name.data());
  for (int i = 2; i < argc; ++i)
    args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execv(prog.c_str(), args.data());
  std::fprintf(stderr, "perch-hil: cannot run %s: %s\n", prog.c_str(), std::strerror(errno));
  return 127;
}
