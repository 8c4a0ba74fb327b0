// `cmake --install`: the installed seiche checks and runs an installed scene,
// and its `plot` finds the installed tools from any folder.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "cli_harness.h"

namespace fs = std::filesystem;
using seiche_test::scratch;
using seiche_test::slurp;

namespace {
int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(Install, InstalledSeicheRunsAndPlotsFromAnyFolder) {
  const auto dir = scratch("install");
  const fs::path prefix = dir / "prefix";
  const std::string log = (dir / "install.log").string();
  ASSERT_EQ(shell("'" CMAKE_COMMAND "' --install '" SEICHE_BINARY_DIR "' --prefix '" + prefix.string() + "' > '" + log +
                  "' 2>&1"),
            0)
      << slurp(log);
  const fs::path exe = prefix / "bin" / "seiche";
  const fs::path share = prefix / "share" / "seiche";
  for (const fs::path& p : {exe, share / "tools" / "plot.py", share / "tools" / "seiche_results.py",
                            share / "configs" / "dry_vibration.yaml", share / "data" / "ground_motions", share / "CITATION.cff"})
    EXPECT_TRUE(fs::exists(p)) << p;
  // From a folder that is neither the source nor the build tree.
  const fs::path work = dir / "elsewhere";
  fs::create_directories(work);
  const std::string in_work = "cd '" + work.string() + "' && '" + exe.string() + "' ";
  const std::string out = (dir / "out.txt").string();
  EXPECT_EQ(shell(in_work + "check '" + (share / "configs" / "paper" / "elcentro_wet.yaml").string() + "' > '" + out +
                  "' 2>&1"),
            0)
      << slurp(out);
  ASSERT_EQ(shell(in_work + "run '" + (share / "configs" / "dry_vibration.yaml").string() +
                  "' --set time.end=0.3 --quiet --output run > '" + out + "' 2>&1"),
            0)
      << slurp(out);
  ASSERT_EQ(shell(in_work + "plot run > '" + out + "' 2>&1"), 0) << slurp(out);
  EXPECT_TRUE(fs::exists(work / "run" / "summary.txt")) << slurp(out);
  bool png = false;
  for (const auto& e : fs::directory_iterator(work / "run")) png = png || e.path().extension() == ".png";
  EXPECT_TRUE(png) << slurp(out);
  // The Python module imports from the installed tools.
  EXPECT_EQ(shell("cd '" + work.string() + "' && PYTHONPATH='" + (share / "tools").string() +
                  "' /usr/bin/python3 -c 'import seiche_results' > '" + out + "' 2>&1"),
            0)
      << slurp(out);
}
