// RunWriter: layout, units attributes, snapshots with XDMF, and a run that is
// killed after a flush leaves a readable file.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "io_h5.h"  // private to seiche_io: its failure messages
#include "seiche/core/errors.h"
#include "seiche/core/output.h"

namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("seiche_io_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(p);
  return p;
}

std::vector<double> read_vector(hid_t file, const std::string& path) {
  const hid_t set = H5Dopen2(file, path.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << path;
  if (set < 0) return {};
  const hid_t space = H5Dget_space(set);
  const hsize_t n = static_cast<hsize_t>(H5Sget_simple_extent_npoints(space));
  std::vector<double> v(n);
  if (n) H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(set);
  return v;
}

std::string read_string_attribute(hid_t obj, const std::string& name) {
  const hid_t attr = H5Aopen(obj, name.c_str(), H5P_DEFAULT);
  if (attr < 0) return "(missing)";
  const hid_t type = H5Aget_type(attr);
  std::string s(H5Tget_size(type), '\0');
  H5Aread(attr, type, s.data());
  H5Tclose(type);
  H5Aclose(attr);
  return std::string(s.c_str());
}

}  // namespace

TEST(RunWriter, WritesSeriesWithUnitsMetaAndSnapshots) {
  const fs::path dir = temp_dir("layout");
  {
    seiche::RunWriter w(dir.string(), "name: t\n", 1000.0);
    for (int i = 0; i < 10; ++i) {
      w.begin_row(0.1 * i);
      w.put("tip_displacement_x", "m", 0.01 * i);
      w.put("kinetic_energy_per_mass_solid", "J/kg", 2.0 * i);
      w.end_row();
    }
    seiche::Snapshot s;
    s.name = "plate";
    s.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    s.quads = {{0, 1, 2, 3}};
    s.point_fields.push_back({"displacement", "m", 2, std::vector<double>(8, 0.5)});
    s.cell_fields.push_back({"von_mises_stress", "Pa", 1, {3.0}});
    w.snapshot({s}, 0.9);
    w.put("measured_period_solid", 0.178, "s");
    EXPECT_EQ(w.series("tip_displacement_x").size(), 10u);
  }
  const hid_t f = H5Fopen((dir / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const auto t = read_vector(f, "/timeseries/time");
  ASSERT_EQ(t.size(), 10u);
  EXPECT_DOUBLE_EQ(t[9], 0.9);
  const auto x = read_vector(f, "/timeseries/tip_displacement_x");
  ASSERT_EQ(x.size(), 10u);
  EXPECT_DOUBLE_EQ(x[3], 0.03);
  const hid_t set = H5Dopen2(f, "/timeseries/kinetic_energy_per_mass_solid", H5P_DEFAULT);
  EXPECT_EQ(read_string_attribute(set, "units"), "J/kg");
  H5Dclose(set);
  const hid_t meta = H5Gopen2(f, "/meta", H5P_DEFAULT);
  EXPECT_EQ(read_string_attribute(meta, "scene"), "name: t\n");
  EXPECT_NE(read_string_attribute(meta, "hdf5_version"), "(missing)");
  H5Gclose(meta);
  EXPECT_DOUBLE_EQ(read_vector(f, "/meta/measured_period_solid")[0], 0.178);
  EXPECT_GT(H5Lexists(f, "/fields/plate/000000/points", H5P_DEFAULT), 0);
  H5Fclose(f);
  std::ifstream x_in(dir / "plate.xdmf");
  std::stringstream ss;
  ss << x_in.rdbuf();
  EXPECT_NE(ss.str().find("run.h5:/fields/plate/000000/von_mises_stress"), std::string::npos);
  EXPECT_NE(ss.str().find("<Time Value=\"0.9\"/>"), std::string::npos);
  fs::remove_all(dir);
}

TEST(RunWriter, SeriesMissingFromARowIsAnError) {
  const fs::path dir = temp_dir("missing");
  seiche::RunWriter w(dir.string(), "", 1000.0);
  w.begin_row(0.0);
  w.put("a", "m", 1.0);
  w.put("b", "m", 1.0);
  w.end_row();
  w.begin_row(0.1);
  w.put("a", "m", 1.0);
  EXPECT_THROW(w.end_row(), seiche::RunError);
  fs::remove_all(dir);
}

TEST(RunWriter, KilledRunKeepsRowsUpToTheLastFlush) {
  const fs::path dir = temp_dir("killed");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    seiche::RunWriter w(dir.string(), "name: killed\n", 1000.0);
    for (int i = 0; i < 100; ++i) {
      w.begin_row(i * 0.01);
      w.put("q", "m", i);
      w.end_row();
      if (i == 49) w.flush();
    }
    _exit(0);  // no destructor, no final flush: like a kill
  }
  int status = 0;
  waitpid(pid, &status, 0);
  const hid_t f = H5Fopen((dir / "run.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const auto q = read_vector(f, "/timeseries/q");
  EXPECT_EQ(q.size(), 50u);
  H5Fclose(f);
  fs::remove_all(dir);
}

// Every HDF5 failure says which call failed, on which object, and why
// (issue 13, item 6): the reason comes from HDF5's own error stack, which
// is kept while its printing is off.
TEST(H5Errors, AFailedCallNamesItsObjectAndHdf5sReason) {
  const fs::path dir = temp_dir("h5errors");
  fs::create_directories(dir);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string path = (dir / "f.h5").string();
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(file, 0);
  const double v[2] = {1.0, 2.0};
  seiche::h5::write_matrix(file, "twice", v, 2, 1, H5T_NATIVE_DOUBLE);
  std::string what;
  try {
    seiche::h5::write_matrix(file, "twice", v, 2, 1, H5T_NATIVE_DOUBLE);
  } catch (const seiche::RunError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("HDF5: H5Dcreate2 twice failed: H5Dcreate2: "), std::string::npos) << what;
  EXPECT_NE(what.find("exists"), std::string::npos) << what;  // HDF5's reason: the name is taken
  std::printf("%s\n", what.c_str());
  what.clear();
  try {
    seiche::h5::check(H5Gclose(static_cast<hid_t>(-5)), "H5Gclose of a bad id");
  } catch (const seiche::RunError& e) {
    what = e.what();
  }
  EXPECT_NE(what.find("HDF5: H5Gclose of a bad id failed: H5Gclose: "), std::string::npos) << what;
  std::printf("%s\n", what.c_str());
  H5Fclose(file);
  fs::remove_all(dir);
}
