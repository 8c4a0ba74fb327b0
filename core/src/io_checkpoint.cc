// Checkpoint files (state.h): /values/<key> one 1-D dataset of doubles per
// key, /texts/<key> one dataset of bytes per text (no attribute, so a
// resolved scene of any size fits).
#include <fcntl.h>
#include <unistd.h>

#include <sys/statvfs.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io_h5.h"
#include "seiche/core/state.h"

namespace seiche {

using h5::check;
using h5::H5Handle;

namespace {

// Flushes a file's data (or a folder's entries) to the disk, so that the
// rename after it never points at a file whose blocks are still in the page
// cache (a reboot), and the renames last.
void sync_path(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw RunError("cannot reopen '" + path + "' to sync it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  const int e = errno;
  ::close(fd);
  if (rc != 0) throw RunError("cannot sync '" + path + "': " + std::strerror(e));
}

template <class T>
std::vector<T> read_1d(hid_t group, const std::string& name, hid_t type) {
  H5Handle set(H5Dopen2(group, name.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2 " + name);
  H5Handle space(H5Dget_space(set), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) h5::fail("H5Sget_simple_extent_npoints " + name);
  std::vector<T> v(static_cast<std::size_t>(n));
  if (n > 0) check(H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "H5Dread " + name);
  return v;
}

}  // namespace

std::string checkpoint_file(const std::string& dir) { return dir + "/checkpoint.h5"; }
std::string previous_checkpoint_file(const std::string& dir) { return dir + "/checkpoint.previous.h5"; }

void write_checkpoint(const std::string& path, const std::string& previous, const StateArchive& state) {
  const std::string tmp = path + ".tmp";
  // Room for it, with a margin: HDF5 that runs out of space leaves a file
  // it may fail to close (and HDF5 1.10 retries that close at exit).
  double bytes = 64.0 * 1024.0;
  for (const auto& [key, v] : state.values()) bytes += 8.0 * static_cast<double>(v.size()) + 1024.0;
  for (const auto& [key, t] : state.texts()) bytes += static_cast<double>(t.size()) + 1024.0;
  struct statvfs fs {};
  const std::string dir = std::filesystem::path(path).parent_path().string();
  if (statvfs(dir.empty() ? "." : dir.c_str(), &fs) == 0 &&
      static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize) < 2.0 * bytes)
    throw RunError("the disk holding '" + dir + "' has no room for a checkpoint of about " +
                   std::to_string(static_cast<long>(bytes / 1024)) + " KiB");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    const H5Handle fapl = h5::file_access();
    H5Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose, "H5Fcreate " + tmp);
    H5Handle values(H5Gcreate2(file, "/values", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    H5Handle texts(H5Gcreate2(file, "/texts", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    for (const auto& [key, v] : state.values())
      h5::write_matrix(values.get(), key, v.data(), v.size(), 1, H5T_NATIVE_DOUBLE);
    for (const auto& [key, t] : state.texts())
      h5::write_matrix(texts.get(), key, t.data(), t.size(), 1, H5T_NATIVE_CHAR);
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), "H5Fflush " + tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  sync_path(tmp);
  if (::access(path.c_str(), F_OK) == 0 && std::rename(path.c_str(), previous.c_str()) != 0)
    throw RunError("cannot rename '" + path + "' to '" + previous + "': " + std::strerror(errno));
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    throw RunError("cannot rename '" + tmp + "' to '" + path + "': " + std::strerror(errno));
  sync_path(dir.empty() ? "." : dir);  // the renames themselves
}

StateArchive read_checkpoint(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  StateArchive state;
  try {
    const H5Handle fapl = h5::file_access();
    H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl), H5Fclose, "H5Fopen " + path);
    H5Handle values(H5Gopen2(file, "/values", H5P_DEFAULT), H5Gclose, "H5Gopen2 /values");
    H5Handle texts(H5Gopen2(file, "/texts", H5P_DEFAULT), H5Gclose, "H5Gopen2 /texts");
    for (const std::string& key : h5::link_names(values, "/values")) state.put(key, read_1d<double>(values, key, H5T_NATIVE_DOUBLE));
    for (const std::string& key : h5::link_names(texts, "/texts")) {
      const std::vector<char> t = read_1d<char>(texts, key, H5T_NATIVE_CHAR);
      state.put_text(key, std::string(t.begin(), t.end()));
    }
  } catch (const RunError& e) {
    throw RunError("cannot read the checkpoint '" + path + "': " + e.what());
  }
  return state;
}

}  // namespace seiche
