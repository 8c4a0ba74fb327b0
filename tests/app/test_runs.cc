// Short real runs through the command line: the HDF5 layout a user reads.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <thread>

#include "cli_harness.h"
#include "h5_read.h"

using namespace seiche_test;

namespace {

std::vector<double> read_series(const std::string& file, const std::string& name) {
  return read_dataset(file, "/timeseries/" + name);
}

// The rigid plate of configs/rigid_plate_oscillating.yaml moved at 2 Hz,
// 2 mm, for 0.3 s at dx = 6 mm, every step a row, with `extra` settings.
Result run_rigid_plate_2hz(const std::filesystem::path& dir, const std::string& extra) {
  return run_config("rigid_plate_oscillating.yaml", dir / "out",
                    "--set fluid.dx=0.006 --set time.end=0.3 --set output.timeseries_interval=0 --set "
                    "coupling.rigid_walls[0].motion.frequency=2.0 --set "
                    "\"coupling.rigid_walls[0].motion.amplitude=[0.002,0]\" " +
                        extra,
                    dir);
}

}  // namespace

TEST(Runs, DryVibrationWritesTipHistoryAndSnapshots) {
  const auto dir = scratch("dry_run");
  const auto out = dir / "out";
  const auto r = run_config("dry_vibration.yaml", out, "--set time.end=0.05 --set output.snapshot_interval=0.025", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string h5 = (out / "run.h5").string();
  const auto t = read_series(h5, "time");
  const auto x = read_series(h5, "tip_displacement_x");
  ASSERT_GT(t.size(), 10u);
  EXPECT_EQ(x.size(), t.size());
  EXPECT_NEAR(t.back(), 0.05, 1e-12);
  EXPECT_TRUE(std::filesystem::exists(out / "plate.xdmf"));
  const std::string xdmf = slurp(out / "plate.xdmf");
  EXPECT_NE(xdmf.find("von_mises"), std::string::npos);
  // The sidecar is written to a temporary file and renamed (issue 13, item 5).
  EXPECT_FALSE(std::filesystem::exists(out / "plate.xdmf.tmp"));
  EXPECT_NE(xdmf.find("run.h5:/fields/plate/000001"), std::string::npos) << xdmf;
}

// The sidecars of a wet run open in meshio (Debian's python3-meshio, the
// reader ParaView users script with) and give exactly run.h5's points, cells
// and arrays: the particles as vertex cells, the plate's stress as a tensor,
// the plate's outline with the nodal loads that sum to its force series.
TEST(Runs, XdmfSidecarsReadWithMeshio) {
  const auto dir = scratch("meshio");
  const auto out = dir / "out";
  const auto r = run_config("wet_free_vibration.yaml", out,
                            "--set fluid.dx=0.006 --set time.end=0.004 --set output.snapshot_interval=0.002 "
                            "--set output.plate_outlines=true",
                            dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string xdmf = slurp(out / "particles.xdmf");
  EXPECT_NE(xdmf.find("/vertices</DataItem>"), std::string::npos) << xdmf.substr(0, 800);
  EXPECT_NE(slurp(out / "plate.xdmf").find("AttributeType=\"Tensor\""), std::string::npos);
  const auto log = dir / "meshio.txt";
  const std::string cmd = "/usr/bin/python3 '" SEICHE_SOURCE_DIR "/tests/app/run_folder_check.py' sidecars '" + out.string() +
                          "' > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string said = slurp(log);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0)
      << said << "(python3-meshio is installed by scripts/setup.sh)";
  std::printf("%s", said.c_str());
  EXPECT_NE(said.find("particles.xdmf: 3 steps"), std::string::npos) << said;
  EXPECT_NE(said.find("\nplate.xdmf: 3 steps"), std::string::npos) << said;  // not outline_plate's
  EXPECT_NE(said.find("outline_plate.xdmf: 3 steps"), std::string::npos) << said;
  EXPECT_NE(said.find("outline_plate: the nodal loads sum to the force series at "), std::string::npos)
      << said;
}

// `seiche export` (issue 14): the time series on a uniform grid as CSV, and
// the snapshots as .vtu files with a .pvd series per kind, each equal to
// run.h5 (checked with h5py and meshio by tests/app/run_folder_check.py).
TEST(Runs, ExportWritesCsvAndVtkEqualToTheRun) {
  const auto dir = scratch("export");
  const auto out = dir / "out";
  const auto exported = dir / "exported";
  auto r = run_config("wet_free_vibration.yaml", out,
                      "--set fluid.dx=0.006 --set time.end=0.004 --set output.snapshot_interval=0.002", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  r = run_seiche("export '" + out.string() + "' --csv --dt 0.0005 --vtk --output '" + exported.string() + "'", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("timeseries.csv"), std::string::npos) << r.out;
  const auto log = dir / "export.txt";
  const std::string cmd = "/usr/bin/python3 '" SEICHE_SOURCE_DIR "/tests/app/run_folder_check.py' export '" +
                          out.string() + "' '" + exported.string() + "' 0.0005 > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string said = slurp(log);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << said;
  std::printf("%s", said.c_str());
  EXPECT_NE(said.find("timeseries.csv: 9 rows at 0.0005 s"), std::string::npos) << said;
  EXPECT_NE(said.find("particles.pvd: 3 snapshots"), std::string::npos) << said;
  EXPECT_NE(said.find("plate.pvd: 3 snapshots"), std::string::npos) << said;
}

// The structure ghosts' work on the water (issue 17): while a rigid wall
// starts moving from rest, what it does on the water through its loads
// (work_pressure_structures) is what its ghost pairs give the water, kinetic
// plus internal, within 3 % (docs/fluid.md, "The energy budget").
TEST(Runs, StructureGhostsPassTheWallsWorkToTheWater) {
  const auto dir = scratch("ghost_work");
  const auto out = dir / "out";
  const auto r = run_rigid_plate_2hz(dir, "");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string h5 = (out / "run.h5").string();
  const auto structures = read_series(h5, "work_pressure_structures");
  const auto kinetic = read_series(h5, "work_ghosts_kinetic_fluid");
  const auto internal = read_series(h5, "work_ghosts_internal_fluid");
  ASSERT_FALSE(structures.empty());
  ASSERT_EQ(kinetic.size(), structures.size());
  ASSERT_EQ(internal.size(), structures.size());
  const double wall = -structures.back(), ghosts = kinetic.back() + internal.back();
  std::printf("0.3 s: the wall's work on the water %.5e J/m, its ghosts' %.5e J/m (kinetic %.5e, internal %.5e)\n",
              wall, ghosts, kinetic.back(), internal.back());
  EXPECT_GT(wall, 1e-3);
  EXPECT_NEAR(ghosts / wall, 1.0, 0.03);
}

// The water's energy budget closes (issue 17; docs/fluid.md, "The energy
// budget"): beside a rigid plate moving at 2 Hz in a low-dissipation water,
// the change of the water's mechanical energy is the sum of the terms'
// work (ghosts, viscosity, density diffusion, tank images, surface hold,
// contact, the pressure's time lag) within 1 % of their sizes, the
// pressure's lag is below 2 % of the wall's work, and the particles'
// dissipated_energy adds up to what the viscosity and the diffusion took.
TEST(Runs, TheWatersEnergyBudgetCloses) {
  const auto dir = scratch("energy_terms");
  const auto out = dir / "out";
  const auto r = run_rigid_plate_2hz(dir,
                                     "--set output.snapshot_interval=0.3 --set fluid.energy_terms=true "
                                     "--set fluid.viscosity.alpha=0.02 --set fluid.viscosity.beta=0 --set fluid.xsph=0 "
                                     "--set fluid.density_diffusion.delta=0.1 --set fluid.free_surface=no_tension");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string h5 = (out / "run.h5").string();
  const auto energy = read_series(h5, "mechanical_energy_fluid");
  ASSERT_GT(energy.size(), 10u);
  double sum = 0.0, size = 0.0;
  for (const char* term : {"work_ghosts_kinetic_fluid", "work_ghosts_internal_fluid", "work_viscosity_fluid",
                           "work_density_diffusion_fluid", "work_images_kinetic_fluid", "work_images_internal_fluid",
                           "work_surface_hold_fluid", "work_pressure_lag_fluid", "work_shifting_fluid",
                           "work_xsph_fluid", "work_contact_fluid", "work_table_fluid"}) {
    const auto w = read_series(h5, term);
    ASSERT_EQ(w.size(), energy.size()) << term;
    std::printf("  %-30s %+.4e J/m\n", term, w.back() - w.front());
    sum += w.back() - w.front();
    size += std::abs(w.back() - w.front());
  }
  const double change = energy.back() - energy.front();
  std::printf("0.3 s: the water's mechanical energy changes by %+.4e J/m, the terms' work %+.4e J/m\n", change, sum);
  EXPECT_NEAR(change, sum, 0.01 * size);
  const auto lag = read_series(h5, "work_pressure_lag_fluid");
  const double wall = -read_series(h5, "work_pressure_structures").back();
  EXPECT_GT(wall, 1e-3);
  EXPECT_LT(std::abs(lag.back()), 0.02 * wall);
  const auto lost = read_dataset(h5, "/fields/particles/000001/dissipated_energy");
  ASSERT_FALSE(lost.empty());
  double total = 0.0;
  for (double e : lost) total += e;
  const double taken = -(read_series(h5, "work_viscosity_fluid").back() + read_series(h5, "work_density_diffusion_fluid").back());
  std::printf("the particles' dissipated_energy %.4e J/m, the viscosity's and diffusion's work %.4e J/m\n", total, taken);
  EXPECT_NEAR(total, taken, 0.05 * std::abs(taken));
}

// A figure measured on a free motion is not made up from a forced one
// (issue 14): a dry plate under a sine table motion to the end has no free
// period or damping ratio, and /meta says why.
TEST(Runs, ForcedRecordsReportNoFreePeriod) {
  const auto dir = scratch("forced_meta");
  const auto out = dir / "out";
  const auto r = run_config("dry_sine.yaml", out, "--set time.end=0.3", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string h5 = (out / "run.h5").string();
  EXPECT_TRUE(read_dataset(h5, "/meta/measured_period_solid").empty());
  EXPECT_EQ(read_meta_text(h5, "measured_period_solid"),
            "not measured: the table moves until the end of the record (no free motion)");
  EXPECT_EQ(read_meta_text(h5, "measured_damping_ratio_solid"),
            "not measured: the table moves until the end of the record (no free motion)");
}

TEST(Runs, SetChangesResolution) {
  const auto dir = scratch("set_resolution");
  const auto r = run_seiche("check " SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml --set solid.plates[0].elements=[2,20]",
                            dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("40 Q"), std::string::npos) << r.out;
}

// The water's settling (fluid.settle_time) shows its own progress line,
// before the run's line, and --quiet silences both. (The run's progress
// clock restarts after the settling; its first line used to take the
// settling's wall time as its first step's. Off a terminal the lines come
// every 10 s, so this short run shows only the final ones.)
TEST(Runs, SettlingShowsItsOwnProgress) {
  const auto dir = scratch("settling_progress");
  const auto out = dir / "out";
  const auto r = run_seiche("run " SEICHE_SOURCE_DIR "/configs/hydrostatic.yaml --output '" + out.string() +
                                "' --set fluid.dx=0.01 --set fluid.settle_time=0.02 --set time.end=0.02",
                            dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::size_t settled = r.err.find("settling: t = 0.0200 / 0.0200 s (100 %)");
  ASSERT_NE(settled, std::string::npos) << r.err;
  const std::size_t run = r.err.find("\nt = 0.0200 / 0.0200 s (100 %)");
  ASSERT_NE(run, std::string::npos) << r.err;
  EXPECT_LT(settled, run) << r.err;
  const auto quiet = run_seiche("run " SEICHE_SOURCE_DIR "/configs/hydrostatic.yaml --output '" + out.string() +
                                    "' --overwrite --set fluid.dx=0.01 --set fluid.settle_time=0.02 --set time.end=0.02 --quiet",
                                dir);
  ASSERT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("settling"), std::string::npos) << quiet.err;
  // The run's clock starts after the settling: 2 s of settling (thousands of
  // steps, seconds of wall time) and a run of 0.01 s (77 steps), whose line
  // says less time elapsed than the settling's (without the restart it
  // would say at least as much).
  const auto slow = run_seiche("run " SEICHE_SOURCE_DIR "/configs/hydrostatic.yaml --output '" + out.string() +
                                   "' --overwrite --set fluid.dx=0.005 --set fluid.settle_time=2.0 --set time.end=0.01",
                               dir);
  ASSERT_EQ(slow.code, 0) << slow.err;
  const auto elapsed_s = [&](const std::string& start) {  // seconds of the line's "elapsed HH:MM:SS", or -1
    const std::size_t at = slow.err.find(start);
    if (at == std::string::npos) return -1;
    const std::size_t e = slow.err.find("elapsed ", at);
    if (e == std::string::npos || e > slow.err.find('\n', at + 1)) return -1;
    int hh = 0, mm = 0, ss = 0;
    if (std::sscanf(slow.err.c_str() + e, "elapsed %d:%d:%d", &hh, &mm, &ss) != 3) return -1;
    return 3600 * hh + 60 * mm + ss;
  };
  const int settling_s = elapsed_s("settling: t = 2.0000 / 2.0000 s (100 %)");
  const int run_s = elapsed_s("\nt = 0.0100 / 0.0100 s (100 %)");
  ASSERT_GE(settling_s, 1) << "the settling took under a second:\n" << slow.err;
  ASSERT_GE(run_s, 0) << slow.err;
  EXPECT_LT(run_s, settling_s) << slow.err;
}

// A folder that holds a run is not overwritten unless asked (issue 13, item 3:
// a second run used to truncate the first one's run.h5 before failing).
TEST(Runs, AFolderThatHoldsARunIsRefusedUnlessOverwrite) {
  const auto dir = scratch("folder_claim");
  const auto out = dir / "out";
  const std::string run = "run " SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml --output '" + out.string() +
                          "' --set time.end=0.01 --quiet";
  ASSERT_EQ(run_seiche(run, dir).code, 0);
  const std::string h5 = (out / "run.h5").string();
  const auto before = std::filesystem::last_write_time(h5);
  auto r = run_seiche(run, dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("already holds a run"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--overwrite"), std::string::npos) << r.err;
  EXPECT_EQ(std::filesystem::last_write_time(h5), before);
  EXPECT_EQ(read_meta_text(h5, "status"), "completed");
  std::ofstream(out / "particles.xdmf") << "<Xdmf/>";  // a sidecar of a run with water
  r = run_seiche(run + " --overwrite --set time.end=0.02", dir);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "particles.xdmf")) << "the replaced run's sidecars go with it";
  EXPECT_NEAR(read_series(h5, "time").back(), 0.02, 1e-12);
  r = run_seiche("check " SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml --overwrite", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--overwrite is an option of seiche run only"), std::string::npos) << r.err;
}

namespace {

// Starts `seiche ARGS...` with stdout and stderr into DIR; returns its pid.
pid_t spawn_seiche(const std::vector<std::string>& args, const std::filesystem::path& dir) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
    if (!freopen(out.c_str(), "w", stdout) || !freopen(err.c_str(), "w", stderr)) _exit(127);
    // The signals at their defaults, as from a terminal: a test run in the
    // background of a non-interactive shell inherits SIGINT ignored, and a
    // run keeps an ignored signal ignored.
    signal(SIGINT, SIG_DFL);
    signal(SIGTERM, SIG_DFL);
    std::vector<char*> argv{const_cast<char*>(SEICHE_EXE)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(SEICHE_EXE, argv.data());
    _exit(127);
  }
  return pid;
}

// A dry run of 1000 s into `out`, flushed every 0.1 s, to be stopped by a signal.
pid_t spawn_long_dry_run(const std::filesystem::path& out, const std::filesystem::path& dir) {
  return spawn_seiche({"run", SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml", "--output", out.string(), "--set",
                       "time.end=1000", "--set", "output.flush_interval=0.1"},
                      dir);
}

// Reaps the child within `seconds` (true), or kills it and returns false.
bool reap_within(pid_t pid, double seconds, int& status) {
  for (int i = 0; i < static_cast<int>(seconds * 20); ++i) {
    if (waitpid(pid, &status, WNOHANG) == pid) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return false;
}

// Waits until the run has written rows past t = `t_min`, at most 60 s. It
// opens the live run.h5 as any reader does, with HDF5's default file
// locking: the writer takes no lock, so a running run can be read.
bool wait_for_rows(const std::string& h5, double t_min) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // a half-written file is expected here
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    if (!std::filesystem::exists(h5)) continue;
    const auto t = read_dataset(h5, "/timeseries/time");
    if (!t.empty() && t.back() > t_min) return true;
  }
  return false;
}

// Kills and reaps the child unless the test reaped it: a failed assertion
// must not leave a 1000 s run going.
struct ChildGuard {
  pid_t pid;
  bool reaped = false;
  ~ChildGuard() {
    if (pid > 0 && !reaped) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
};

}  // namespace

// SIGTERM (and SIGINT, the same path) ends the step, writes everything with
// status "interrupted" and exits 128 + signal (issue 13, item 4); while it
// runs, a second run into the same folder is refused even with --overwrite.
TEST(Runs, SigtermStopsCleanlyAndARunningFolderIsRefused) {
  const auto dir = scratch("sigterm");
  const auto out = dir / "out";
  const std::string h5 = (out / "run.h5").string();
  const pid_t pid = spawn_long_dry_run(out, dir);
  ASSERT_GT(pid, 0);
  ChildGuard guard{pid};
  ASSERT_TRUE(wait_for_rows(h5, 0.01)) << slurp(dir / "stderr.txt");
  const auto second = dir / "second";
  std::filesystem::create_directories(second);
  const auto r = run_config("dry_vibration.yaml", out, "--overwrite --set time.end=0.01", second);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("another seiche run (pid " + std::to_string(pid) + ")"), std::string::npos) << r.err;
  ASSERT_EQ(kill(pid, SIGTERM), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  guard.reaped = true;
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 143);
  const std::string err = slurp(dir / "stderr.txt");
  EXPECT_NE(err.find("interrupted by SIGTERM at t = "), std::string::npos) << err;
  const std::string st = read_meta_text(h5, "status");
  EXPECT_EQ(st.rfind("interrupted: SIGTERM at t = ", 0), 0u) << st;
  const auto t = read_series(h5, "time");
  const auto x = read_series(h5, "tip_displacement_x");
  ASSERT_GT(t.size(), 10u);
  EXPECT_EQ(x.size(), t.size());
  EXPECT_LT(t.back(), 1000.0);
  EXPECT_GT(read_dataset(h5, "/meta/wall_time_loop_s").size(), 0u);
}

// Ctrl-C ends the run like SIGTERM but with 130; a second signal before the
// run has stopped ends it at once (issue 13, item 4). The child is stopped
// while both signals are sent, so that both are pending when it continues.
TEST(Runs, SigintStopsWith130AndASecondSignalEndsItAtOnce) {
  const auto dir = scratch("sigint");
  for (const bool twice : {false, true}) {
    const auto out = dir / (twice ? "twice" : "once");
    const std::string h5 = (out / "run.h5").string();
    const pid_t pid = spawn_long_dry_run(out, dir);
    ASSERT_GT(pid, 0);
    ChildGuard guard{pid};
    ASSERT_TRUE(wait_for_rows(h5, 0.01)) << slurp(dir / "stderr.txt");
    if (twice) {
      ASSERT_EQ(kill(pid, SIGSTOP), 0);
    }
    ASSERT_EQ(kill(pid, SIGINT), 0);
    if (twice) {
      ASSERT_EQ(kill(pid, SIGTERM), 0);
      ASSERT_EQ(kill(pid, SIGCONT), 0);
    }
    int status = 0;
    const bool reaped = reap_within(pid, 60.0, status);
    guard.reaped = true;
    ASSERT_TRUE(reaped) << "still running 60 s after the signal";
    if (!twice) {
      ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
      EXPECT_EQ(WEXITSTATUS(status), 130);
      EXPECT_EQ(read_meta_text(h5, "status").rfind("interrupted: SIGINT at t = ", 0), 0u);
    } else {
      ASSERT_TRUE(WIFSIGNALED(status)) << "exited " << (WIFEXITED(status) ? WEXITSTATUS(status) : -1);
      EXPECT_TRUE(WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM) << WTERMSIG(status);
      EXPECT_EQ(read_meta_text(h5, "status"), "running");
      EXPECT_GT(read_series(h5, "time").size(), 0u);  // the rows flushed before it stay
    }
  }
}

// A stop signal while the water settles (fluid.settle_time, here 100 s) ends
// the run at the settling's next step: exit 130, status "interrupted ...
// while the water settled", no row and no checkpoint (the half-settled water
// is no state to go on from), so `seiche resume` refuses the folder.
TEST(Runs, SigintWhileTheWaterSettlesStopsWithoutACheckpoint) {
  const auto dir = scratch("sigint_settling");
  const auto out = dir / "out";
  const std::string h5 = (out / "run.h5").string();
  const pid_t pid = spawn_seiche({"run", SEICHE_SOURCE_DIR "/configs/hydrostatic.yaml", "--output", out.string(), "--set",
                                  "fluid.dx=0.005", "--set", "fluid.settle_time=100", "--set", "time.end=0.01"},
                                 dir);
  ASSERT_GT(pid, 0);
  ChildGuard guard{pid};
  for (int i = 0; i < 600 && !std::filesystem::exists(h5); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  ASSERT_TRUE(std::filesystem::exists(h5)) << slurp(dir / "stderr.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  const bool reaped = reap_within(pid, 60.0, status);
  guard.reaped = true;
  ASSERT_TRUE(reaped) << "still settling 60 s after the signal";
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string err = slurp(dir / "stderr.txt");
  EXPECT_NE(err.find("interrupted by SIGINT while the water settled, at "), std::string::npos) << err;
  EXPECT_NE(err.find("no checkpoint was written"), std::string::npos) << err;
  const std::string st = read_meta_text(h5, "status");
  EXPECT_EQ(st.rfind("interrupted: SIGINT while the water settled, at ", 0), 0u) << st;
  EXPECT_TRUE(read_dataset(h5, "/timeseries/time").empty());
  EXPECT_FALSE(std::filesystem::exists(out / "checkpoint.h5"));
  const auto r = run_seiche("resume '" + out.string() + "'", dir);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("holds no checkpoint"), std::string::npos) << r.err;
}

// SIGKILL at five moments while a wet run writes rows and snapshots often
// (issue 13, "a kill test"): each time run.h5 opens with status "running",
// its series have equal lengths, and every sidecar is whole, lists only what
// run.h5 holds and opens in meshio (tests/app/run_folder_check.py killed).
TEST(Runs, SigkillLeavesAReadableRun) {
  std::mt19937 random(20261218);  // fixed: the same five moments every time
  std::uniform_int_distribution<int> after_ms(100, 2500);
  for (int k = 0; k < 5; ++k) {
    const auto dir = scratch("sigkill_" + std::to_string(k));
    const auto out = dir / "out";
    const std::string h5 = (out / "run.h5").string();
    const pid_t pid =
        spawn_seiche({"run", SEICHE_SOURCE_DIR "/configs/wet_free_vibration.yaml", "--output", out.string(), "--set",
                      "fluid.dx=0.006", "--set", "time.end=1000", "--set", "output.snapshot_interval=0.002", "--set",
                      "output.flush_interval=0.05", "--quiet"},
                     dir);
    ASSERT_GT(pid, 0);
    ChildGuard guard{pid};
    ASSERT_TRUE(wait_for_rows(h5, 0.0)) << slurp(dir / "stderr.txt");
    const int wait = after_ms(random);
    std::this_thread::sleep_for(std::chrono::milliseconds(wait));
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    guard.reaped = true;
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    const auto log = dir / "check.txt";
    const std::string cmd = "/usr/bin/python3 '" SEICHE_SOURCE_DIR "/tests/app/run_folder_check.py' killed '" +
                            out.string() + "' > '" + log.string() + "' 2>&1";
    const int rc = std::system(cmd.c_str());
    const std::string said = slurp(log);
    EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << "killed " << wait << " ms after the first rows: " << said;
    std::printf("killed %d ms after the first rows: %s", wait, said.c_str());
    // A plate's outline snapshots are opt-in (output.plate_outlines).
    EXPECT_FALSE(std::filesystem::exists(out / "outline_plate.xdmf"));
    std::fflush(stdout);  // before the next fork copies the buffer
    std::filesystem::remove_all(dir);
  }
}

// `seiche resume` (issue 13, "Restart"): a coupled run killed by SIGKILL
// after a checkpoint and resumed gives, on one thread, every time series of
// the uninterrupted run to the bit, and run.h5 says where it resumed. Two
// scenes: the plate in water (plate solver, contact, ghosts) and the rigid
// wall in a low-dissipation water with every carried array switched on
// (shifting, gradient correction, surface hold, energy terms).
TEST(Runs, AKilledRunResumedRepeatsTheUninterruptedRun) {
  struct Case {
    std::string scene, sets;
  };
  const std::vector<Case> cases = {
      {"wet_free_vibration.yaml", "fluid.dx=0.006 time.end=0.4"},
      {"rigid_plate_oscillating.yaml",
       "fluid.dx=0.006 time.end=0.8 fluid.viscosity.alpha=0.02 fluid.viscosity.beta=0 fluid.xsph=0 "
       "fluid.density_diffusion.delta=0.1 fluid.free_surface=no_tension fluid.shifting=fickian "
       "fluid.gradient_correction=kernel fluid.energy_terms=true coupling.rigid_walls[0].motion.frequency=2.0"},
  };
  for (const Case& c : cases) {
    const auto dir = scratch("resume");
    std::vector<std::string> args = {"run", SEICHE_SOURCE_DIR "/configs/" + c.scene};
    std::istringstream sets(c.sets + " fluid.threads=1 output.timeseries_interval=0 output.snapshot_interval=0.05");
    for (std::string s; sets >> s;) args.insert(args.end(), {"--set", s});
    args.push_back("--quiet");
    // The uninterrupted run.
    std::vector<std::string> whole = args;
    whole.insert(whole.end(), {"--output", (dir / "whole").string(), "--set", "output.checkpoint_interval=0"});
    int status = 0;
    const pid_t pid_whole = spawn_seiche(whole, dir);
    ASSERT_TRUE(reap_within(pid_whole, 120, status) && WIFEXITED(status) && WEXITSTATUS(status) == 0)
        << c.scene << ": " << slurp(dir / "stderr.txt");
    // The same, checkpointed often, killed after its second checkpoint.
    const auto out = dir / "killed";
    std::vector<std::string> killed = args;
    killed.insert(killed.end(), {"--output", out.string(), "--set", "output.checkpoint_interval=0.2", "--set",
                                 "output.flush_interval=0.1"});
    const pid_t pid = spawn_seiche(killed, dir);
    ASSERT_GT(pid, 0);
    ChildGuard guard{pid};
    bool checkpointed = false;
    for (int i = 0; i < 600 && !checkpointed; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      checkpointed = std::filesystem::exists(out / "checkpoint.previous.h5");
    }
    ASSERT_TRUE(checkpointed) << c.scene << ": " << slurp(dir / "stderr.txt");
    ASSERT_EQ(kill(pid, SIGKILL), 0);
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    guard.reaped = true;
    if (WIFEXITED(status)) {  // it finished first: the test would prove nothing
      ADD_FAILURE() << c.scene << ": the run ended before it was killed; make it longer";
      continue;
    }
    const std::string h5 = (out / "run.h5").string(), ref = (dir / "whole" / "run.h5").string();
    const double t_killed = read_series(h5, "time").back();
    const auto r = run_seiche("resume '" + out.string() + "' --quiet", dir);
    ASSERT_EQ(r.code, 0) << c.scene << ": " << r.err;
    EXPECT_EQ(read_meta_text(h5, "status"), "completed");
    EXPECT_NE(read_meta_text(h5, "resumed").find("at t = "), std::string::npos);
    const auto names = list_group(ref, "/timeseries");
    ASSERT_EQ(list_group(h5, "/timeseries"), names);
    const auto t = read_series(h5, "time");
    EXPECT_LT(t_killed, t.back()) << c.scene;
    for (const std::string& name : names) {
      const auto a = read_series(ref, name), b = read_series(h5, name);
      ASSERT_EQ(a.size(), b.size()) << c.scene << ": " << name;
      std::size_t differ = 0;
      for (std::size_t i = 0; i < a.size(); ++i)
        if (std::memcmp(&a[i], &b[i], sizeof(double)) != 0) ++differ;
      EXPECT_EQ(differ, 0u) << c.scene << ": " << name << " differs on " << differ << " of " << a.size() << " rows";
    }
    EXPECT_EQ(list_group(h5, "/fields/particles"), list_group(ref, "/fields/particles")) << c.scene;
  }
}

// A completed run goes on to a later end with `resume --set time.end=`; and
// what resume refuses (exit 2, run.h5 untouched): a complete run with no
// new end, a setting other than time.end, a scene file changed since the run
// started, and a folder whose run left no checkpoint (a new run there
// removes the old run's).
TEST(Runs, ResumeExtendsACompletedRunAndRefusesWhatItCannotContinue) {
  const auto dir = scratch("resume_extend");
  const std::string scene = write_scene(dir, "dry.yaml", slurp(SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml"));
  const auto out = dir / "out";
  const std::string h5 = (out / "run.h5").string();
  auto r = run_seiche("run '" + scene + "' --output '" + out.string() + "' --set time.end=0.02 --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto before = read_series(h5, "tip_displacement_x");
  r = run_seiche("resume '" + out.string() + "' --quiet", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("it is complete; give --set time.end=T"), std::string::npos) << r.err;
  r = run_seiche("resume '" + out.string() + "' --set solid.plates[0].thickness=0.01", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("only time.end may be changed"), std::string::npos) << r.err;
  r = run_seiche("resume '" + out.string() + "' --set time.end=0.04 --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(read_meta_text(h5, "status"), "completed");
  const auto t = read_series(h5, "time");
  const auto x = read_series(h5, "tip_displacement_x");
  EXPECT_NEAR(t.back(), 0.04, 1e-12);
  ASSERT_GT(x.size(), before.size());
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(x[i], before[i]) << "row " << i;
  EXPECT_NE(read_meta_text(h5, "scene").find("end: 0.04"), std::string::npos);
  // A comment is not a change (the scene resolves the same); a value is.
  std::string text = slurp(scene);
  std::ofstream(scene) << text << "# a comment\n";
  r = run_seiche("resume '" + out.string() + "' --set time.end=0.05 --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  text.replace(text.find("youngs_modulus: 1.0e7"), 21, "youngs_modulus: 1.1e7");
  std::ofstream(scene) << text;
  r = run_seiche("resume '" + out.string() + "' --set time.end=0.06", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("has changed since the run started"), std::string::npos) << r.err;
  EXPECT_NEAR(read_series(h5, "time").back(), 0.05, 1e-12);
  // A new run into the folder takes the old run's checkpoints away with it.
  ASSERT_TRUE(std::filesystem::exists(out / "checkpoint.h5"));
  text.replace(text.find("youngs_modulus: 1.1e7"), 21, "youngs_modulus: 1.0e7");
  std::ofstream(scene) << text;
  r = run_seiche("run '" + scene + "' --output '" + out.string() +
                     "' --overwrite --set time.end=0.01 --set output.checkpoint_interval=0 --quiet",
                 dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out / "checkpoint.h5"));
  EXPECT_FALSE(std::filesystem::exists(out / "checkpoint.previous.h5"));
  r = run_seiche("resume '" + out.string() + "' --set time.end=0.02", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("holds no checkpoint"), std::string::npos) << r.err;
}

namespace {

// The names in the first column of docs/output.md's "Time-series names"
// table, as patterns: `<s>` (a structure's suffix) may be empty or
// `_<name>`, any other `<...>` is a name.
std::vector<std::pair<std::string, std::regex>> listed_series() {
  std::stringstream doc(slurp(SEICHE_SOURCE_DIR "/docs/output.md"));
  std::vector<std::pair<std::string, std::regex>> out;
  bool in_section = false;
  for (std::string line; std::getline(doc, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## Time-series names";
    if (!in_section || line.rfind("| `", 0) != 0) continue;
    const std::string first = line.substr(1, line.find('|', 1) - 1);
    for (std::size_t a = first.find('`'); a != std::string::npos; a = first.find('`', a + 1)) {
      const std::size_t b = first.find('`', a + 1);
      const std::string name = first.substr(a + 1, b - a - 1);
      std::string re;
      for (std::size_t i = 0; i < name.size(); ++i) {
        if (name[i] == '<') {
          const std::size_t e = name.find('>', i);
          re += name.substr(i, e - i + 1) == "<s>" ? "(_[A-Za-z0-9_]+)?" : "[A-Za-z0-9_]+";
          i = e;
        } else {
          re += name[i];
        }
      }
      out.emplace_back(name, std::regex(re));
      a = b;
    }
  }
  return out;
}

}  // namespace

// docs/output.md holds every time-series name a run writes, and no other
// (issue 15, item 5): a dry plate, a sloshing tank with gauges and a probe,
// and one coupled run with everything that adds a series (a table, two
// plates, a monitor with stress, a rigid wall, a probe, the energy terms,
// load passes).
TEST(Runs, EveryWrittenSeriesIsListedInOutputMd) {
  const auto patterns = listed_series();
  ASSERT_GT(patterns.size(), 40u) << "docs/output.md's table did not read";
  const auto dir = scratch("series_names");
  const std::vector<std::pair<std::string, std::string>> runs = {
      {"dry_vibration.yaml", "--set time.end=0.002"},
      {"sloshing_free.yaml", "--set fluid.dx=0.006 --set time.end=0.005"},
      {"wet_forced_response.yaml",
       "--set fluid.dx=0.006 --set time.end=0.002 --set fluid.energy_terms=true --set coupling.load_iterations=1 "
       "--set \"solid.plates=[{name: plate, thickness: 0.003, height: 0.08, base_center: [0.15, 0.0], elements: [2, "
       "20], clamped: [bottom], monitors: [{name: mid, at: [0.15, 0.04], stress: true}]}, {name: gate, thickness: "
       "0.003, height: 0.05, base_center: [0.07, 0.0], elements: [2, 10], clamped: [bottom]}]\" --set "
       "\"coupling.rigid_walls=[{name: block, shape: rectangle, corner: [0.22, 0.0], size: [0.01, 0.03]}]\" --set "
       "\"fluid.probes=[{name: floor, at: [0.1, 0.01]}]\""},
  };
  std::vector<bool> seen(patterns.size(), false);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const auto out = dir / ("run" + std::to_string(k));
    const auto r = run_config(runs[k].first, out, runs[k].second, dir);
    ASSERT_EQ(r.code, 0) << runs[k].first << ": " << r.err;
    for (const std::string& name : list_group((out / "run.h5").string(), "/timeseries")) {
      bool listed = false;
      for (std::size_t p = 0; p < patterns.size(); ++p)
        if (std::regex_match(name, patterns[p].second)) listed = seen[p] = true;
      EXPECT_TRUE(listed) << runs[k].first << " writes '" << name << "', which docs/output.md does not list";
    }
  }
  for (std::size_t p = 0; p < patterns.size(); ++p)
    EXPECT_TRUE(seen[p]) << "docs/output.md lists '" << patterns[p].first << "', which none of these runs writes";
}

// The scene a run stores in /meta (every default written out) is itself a
// valid scene: `seiche check` takes it back, for a dry plate, a water, and a
// rigid wall in water. Numbers are decimal: hexadecimal and text-tagged
// values are refused.
TEST(Runs, StoredSceneIsAValidScene) {
  const auto dir = scratch("stored_scene");
  const std::vector<std::string> scenes = {"dry_vibration.yaml", "sloshing_free.yaml", "rigid_plate_oscillating.yaml"};
  for (const std::string& name : scenes) {
    const auto out = dir / ("run_" + name);
    const auto r = run_seiche("run " SEICHE_SOURCE_DIR "/configs/" + name + " --output '" + out.string() +
                                  "' --set time.end=0.01 --quiet" +
                                  (name == "dry_vibration.yaml" ? "" : " --set fluid.dx=0.006"),
                              dir);
    ASSERT_EQ(r.code, 0) << name << ": " << r.err;
    const std::string stored = write_scene(dir, "stored_" + name, read_meta_text((out / "run.h5").string(), "scene"));
    const auto c = run_seiche("check '" + stored + "'", dir);
    EXPECT_EQ(c.code, 0) << name << ": " << c.err;
  }
  for (const char* v : {"0x10", "0x1p-7", "nan"}) {
    const auto r = run_seiche(std::string("check " SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml --set time.end=") + v, dir);
    EXPECT_EQ(r.code, 2) << v;
    EXPECT_NE(r.err.find(std::string("time.end: value ") + v + ": expected a number"), std::string::npos) << r.err;
  }
  const std::string tagged = write_scene(dir, "tagged.yaml",
                                         slurp(SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml") + "\n# end\n");
  const auto r = run_seiche("check '" + tagged + "' --set 'time.end=!!str 0.5'", dir);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("expected a number, not a text (quoted or !!str)"), std::string::npos) << r.err;
}

// A resolved scene over 64 KiB (HDF5's limit for an attribute in compact
// storage) is stored whole (issue 13, item 6: the run used to fail).
TEST(Runs, AResolvedSceneOver64KiBIsStored) {
  const auto dir = scratch("big_scene");
  std::string text = slurp(SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml");
  const std::string long_name(70000, 'a');
  const auto at = text.find("name: dry_vibration");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("name: dry_vibration").size(), "name: " + long_name);
  const std::string scene = write_scene(dir, "big.yaml", text);
  const auto out = dir / "out";
  const auto r = run_seiche("run '" + scene + "' --output '" + out.string() + "' --set time.end=0.01 --quiet", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string stored = read_meta_text((out / "run.h5").string(), "scene");
  EXPECT_GT(stored.size(), 70000u);
  EXPECT_NE(stored.find(long_name), std::string::npos);
  EXPECT_EQ(read_meta_text((out / "run.h5").string(), "status"), "completed");
}

// The other trigger of item 6: a polygon wall of 3 001 vertices (a circle of
// 2 cm radius under the water) makes a resolved scene over 64 KiB; the run
// stores it whole and completes.
TEST(Runs, APolygonWallOf3001VerticesIsStored) {
  const auto dir = scratch("big_polygon");
  constexpr int kVertices = 3001;
  std::ostringstream wall;
  wall << "\ncoupling:\n  rigid_walls:\n    - name: disc\n      shape: polygon\n      vertices: [";
  std::string last;  // the last vertex as written: found in the stored scene if it is whole
  for (int k = 0; k < kVertices; ++k) {
    const double a = 2.0 * std::acos(-1.0) * k / kVertices;
    std::ostringstream v;
    v.precision(9);
    v << "[" << 0.15 + 0.02 * std::cos(a) << ", " << 0.05 + 0.02 * std::sin(a) << "]";
    last = v.str();
    wall << (k ? ", " : "") << last;
  }
  wall << "]\n";
  const std::string scene =
      write_scene(dir, "polygon.yaml", slurp(SEICHE_SOURCE_DIR "/configs/hydrostatic.yaml") + wall.str());
  const auto out = dir / "out";
  const auto r = run_seiche("run '" + scene + "' --output '" + out.string() +
                                "' --set fluid.dx=0.01 --set time.end=0.002 --set output.timeseries_interval=0.001 --set output.snapshot_interval=0 --quiet",
                            dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string stored = read_meta_text((out / "run.h5").string(), "scene");
  EXPECT_GT(stored.size(), 65536u);
  EXPECT_NE(stored.find("disc"), std::string::npos);
  EXPECT_NE(stored.find(last), std::string::npos) << last;
  EXPECT_EQ(read_meta_text((out / "run.h5").string(), "status"), "completed");
}

// A full disk stops the run before HDF5 writes a record it cannot finish:
// exit 1, a message that names the disk, and every row flushed until then
// readable (issue 13, item 2: it used to crash with exit 139 in HDF5's exit
// handler and leave /timeseries unreadable). Needs a 1 MiB tmpfs, so root.
TEST(Runs, AFullDiskStopsTheRunWithItsRowsReadable) {
  const auto dir = scratch("full_disk");
  const auto disk = dir / "disk";
  std::filesystem::create_directories(disk);
  if (std::system(("mount -t tmpfs -o size=1m tmpfs '" + disk.string() + "' 2>/dev/null").c_str()) != 0)
    GTEST_SKIP() << "cannot mount a tmpfs here (needs root)";
  struct Unmount {
    std::string path;
    ~Unmount() { EXPECT_EQ(std::system(("umount '" + path + "'").c_str()), 0) << "left mounted: " << path; }
  } unmount{disk.string()};
  const auto out = disk / "o";
  const auto r = run_config("dry_vibration.yaml", out, "--set output.flush_interval=0.2", dir);
  const std::string h5 = (out / "run.h5").string();
  const auto t = read_series(h5, "time");
  const auto x = read_series(h5, "tip_displacement_x");
  const std::string status = read_meta_text(h5, "status");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.err.find("is full"), std::string::npos) << r.err;
  EXPECT_EQ(status.rfind("failed: the disk holding", 0), 0u) << status;
  ASSERT_GT(t.size(), 100u);
  EXPECT_EQ(x.size(), t.size());
  // A disk already full at the start: the same message, and no run.h5.
  ASSERT_NE(std::system(("dd if=/dev/zero of='" + (disk / "fill").string() + "' bs=4096 2>/dev/null").c_str()), 0);
  const auto full = run_seiche("run " SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml --output '" +
                                   (disk / "o2").string() + "' --quiet",
                               dir);
  EXPECT_EQ(full.code, 1) << full.err;
  EXPECT_NE(full.err.find("the disk holding '" + (disk / "o2").string() + "' is full"), std::string::npos) << full.err;
  EXPECT_NE(full.err.find("creating run.h5 needs about"), std::string::npos) << full.err;
  EXPECT_FALSE(std::filesystem::exists(disk / "o2" / "run.h5"));
}

// Output-folder problems are the user's: exit 2 before anything runs, with
// the path and the reason (issue 13, item 13).
TEST(Runs, OutputFolderProblemsAreInputErrors) {
  const auto dir = scratch("folder_problems");
  const std::string scene = SEICHE_SOURCE_DIR "/configs/dry_vibration.yaml";
  const auto run = [&](const std::filesystem::path& out, const std::string& extra = "") {
    return run_seiche("run " + scene + " --output '" + out.string() + "' --set time.end=0.01 --quiet " + extra, dir);
  };
  std::ofstream(dir / "a_file") << "x";
  auto r = run(dir / "a_file");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("exists and is not a folder"), std::string::npos) << r.err;
  r = run(dir / "a_file" / "below");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cannot create the folder"), std::string::npos) << r.err;
  r = run(dir / std::string(300, 'n'));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cannot create the folder"), std::string::npos) << r.err;
  std::filesystem::create_directories(dir / "h5_is_dir" / "run.h5");
  r = run(dir / "h5_is_dir", "--overwrite");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("exists and is not a file"), std::string::npos) << r.err;
  std::filesystem::create_directories(dir / "xdmf_is_dir" / "plate.xdmf");
  r = run(dir / "xdmf_is_dir");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("plate.xdmf' is a folder"), std::string::npos) << r.err;
}
