// The command line: help, version, exit codes for bad invocations.
#include <gtest/gtest.h>

#include "cli_harness.h"

using seiche_test::run_seiche;
using seiche_test::scratch;

TEST(Cli, HelpAndVersionExitZero) {
  const auto dir = scratch("help");
  auto r = run_seiche("--help", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("seiche run SCENE.yaml --output DIR"), std::string::npos);
  r = run_seiche("--version", dir);
  EXPECT_EQ(r.code, 0);
  EXPECT_EQ(r.out.rfind("seiche 0.", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("deal.II 9."), std::string::npos) << r.out;
}

TEST(Cli, BadInvocationsExitTwo) {
  const auto dir = scratch("bad_invocation");
  auto r = run_seiche("", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no command given"), std::string::npos);
  r = run_seiche("frobnicate x.yaml", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos);
  r = run_seiche("run " SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("run: --output DIR is required"), std::string::npos);
  r = run_seiche("check " SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml --bogus", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown option '--bogus'"), std::string::npos);
  r = run_seiche("check /nonexistent/scene.yaml", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "seiche: error: /nonexistent/scene.yaml: cannot open the scene file\n");
}

TEST(Cli, CheckPrintsResolvedSceneAndDerivedNumbers) {
  const auto dir = scratch("check");
  const auto r = run_seiche("check " SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml --set time.end=0.5", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("# scene 'dry_vibration'"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("end: 0.5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("number of steps"), std::string::npos) << r.out;
}
