// The output folder of a run: refused when it already holds a run (unless
// the user asks to replace it) or when another seiche run writes to it, and
// held for the run with an advisory lock (flock on DIR/.seiche.lock, which
// the system drops when the process ends, however it ends).
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "seiche/core/errors.h"
#include "seiche/core/output.h"
#include "seiche/core/state.h"

namespace seiche {

namespace {

// Takes the lock on `fd` without waiting: 0 when taken, EWOULDBLOCK when
// another process holds it, another errno when the file system has no locks.
int try_lock(int fd) { return flock(fd, LOCK_EX | LOCK_NB) == 0 ? 0 : errno; }

std::string in_use_message(const std::string& dir, int fd) {
  char buf[32] = {0};
  const ssize_t n = pread(fd, buf, sizeof buf - 1, 0);
  const std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("unknown");
  return "--output: another seiche run (pid " + pid + ") is writing to '" + dir +
         "'; wait for it to end or choose another folder";
}

}  // namespace

OutputFolder::OutputFolder(const std::string& dir, Mode mode) {
  const bool overwrite = mode == Mode::overwrite;
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path d(dir);
  if (fs::exists(d, ec) && !fs::is_directory(d, ec))
    throw InputError("--output: '" + dir + "' exists and is not a folder");
  const fs::path lock = d / ".seiche.lock";
  if (fs::exists(lock, ec)) {
    const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd >= 0) {
      const bool busy = try_lock(fd) == EWOULDBLOCK;
      const std::string message = busy ? in_use_message(dir, fd) : std::string();
      ::close(fd);
      if (busy) throw InputError(message);
    }
  }
  const fs::path h5 = d / "run.h5";
  if (mode == Mode::resume) {
    if (!fs::is_regular_file(h5, ec)) throw InputError("resume: '" + dir + "' holds no run (run.h5)");
    if (::access(h5.c_str(), W_OK) != 0)
      throw InputError("resume: '" + h5.string() + "' cannot be written: " + std::strerror(errno));
  } else if (fs::exists(h5, ec)) {
    if (!fs::is_regular_file(h5, ec))
      throw InputError("--output: '" + h5.string() + "' exists and is not a file; remove it or choose another folder");
    if (!overwrite)
      throw InputError("--output: '" + dir +
                       "' already holds a run (run.h5); give --overwrite to replace it, or another folder");
    if (::access(h5.c_str(), W_OK) != 0)
      throw InputError("--output: '" + h5.string() + "' cannot be replaced: " + std::strerror(errno));
  }
  // The sidecars are renamed into place: a folder in the way would stop the run later.
  if (fs::is_directory(d, ec))
    for (const auto& entry : fs::directory_iterator(d, ec))
      if (entry.path().extension() == ".xdmf" && entry.is_directory(ec))
        throw InputError("--output: '" + entry.path().string() + "' is a folder; remove it or choose another folder");
  fs::create_directories(d, ec);
  if (ec) throw InputError("--output: cannot create the folder '" + dir + "': " + ec.message());
  if (::access(d.c_str(), W_OK) != 0)
    throw InputError("--output: cannot write in '" + dir + "': " + std::strerror(errno));
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw InputError("--output: cannot write in '" + dir + "': " + std::strerror(errno));
  const int lock_error = try_lock(fd_);
  if (lock_error == EWOULDBLOCK) {
    const std::string message = in_use_message(dir, fd_);
    ::close(fd_);
    fd_ = -1;
    throw InputError(message);
  }
  if (lock_error != 0)  // a file system without locks (some network mounts): run unguarded
    std::fprintf(stderr, "seiche: warning: cannot lock '%s' (%s); two runs into this folder would not be stopped\n",
                 lock.c_str(), std::strerror(lock_error));
  if (overwrite) {
    // The sidecars of the run being replaced would list its snapshots.
    for (const auto& entry : fs::directory_iterator(d, ec)) {
      const fs::path& p = entry.path();
      const bool sidecar = p.extension() == ".xdmf" || (p.extension() == ".tmp" && p.stem().extension() == ".xdmf");
      if (sidecar && entry.is_regular_file(ec)) fs::remove(entry.path(), ec);
    }
  }
  if (mode != Mode::resume) {
    // A new run never goes on from an earlier run's checkpoints.
    for (const std::string& p : {checkpoint_file(dir), previous_checkpoint_file(dir), checkpoint_file(dir) + ".tmp"})
      fs::remove(p, ec);
  }
  const std::string pid = std::to_string(getpid());
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    // The pid is only for the message a second run prints; the lock holds without it.
  }
}

OutputFolder::~OutputFolder() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace seiche
