// Runs the seiche executable and captures exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace seiche_test {

struct Result {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// A fresh temporary folder for one test, removed when the test ends
/// without a failure (a failed test's folder stays, to be looked at).
class ScratchDir : public std::filesystem::path {
 public:
  explicit ScratchDir(const std::filesystem::path& p) : std::filesystem::path(p) {
    std::filesystem::remove_all(*this);
    std::filesystem::create_directories(*this);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ec;
    if (!::testing::Test::HasFailure()) std::filesystem::remove_all(*this, ec);
  }
};

inline ScratchDir scratch(const std::string& name) {
  return ScratchDir(std::filesystem::temp_directory_path() / ("seiche_app_" + name + "_" + std::to_string(getpid())));
}

/// Runs `seiche ARGS` (ARGS already shell-quoted as needed).
inline Result run_seiche(const std::string& args, const std::filesystem::path& dir) {
  const auto out = dir / "stdout.txt";
  const auto err = dir / "stderr.txt";
  const std::string cmd = std::string(SEICHE_EXE) + " " + args + " > '" + out.string() + "' 2> '" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// `seiche run configs/SCENE --output OUT ARGS --quiet`, run in `dir` (ARGS
/// shell-quoted as needed).
inline Result run_config(const std::string& scene, const std::filesystem::path& out, const std::string& args,
                         const std::filesystem::path& dir) {
  return run_seiche(
      "run " SEICHE_SOURCE_DIR "/configs/" + scene + " --output '" + out.string() + "' " + args + " --quiet", dir);
}

/// Writes a scene file and returns its path.
inline std::string write_scene(const std::filesystem::path& dir, const std::string& name, const std::string& text) {
  const auto p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

}  // namespace seiche_test
