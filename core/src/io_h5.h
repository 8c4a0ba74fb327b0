// Private to seiche_io: RAII handles and the few HDF5 writes the run file
// and the modes file share.
#pragma once

#include <hdf5.h>

#include <cerrno>
#include <cstring>

#include <string>
#include <vector>

#include "seiche/core/errors.h"

namespace seiche::h5 {

// What HDF5's error stack says about the call that just failed (the stack is
// kept while its printing is off): the API function, and the innermost
// reason with the outer one, e.g. "H5Dcreate2: name already exists (unable
// to create dataset)". Clears the stack.
inline std::string error_stack_text() {
  struct Walk {
    std::string api, inner, outer;
  } walk;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* data) -> herr_t {
        auto& w = *static_cast<Walk*>(data);
        const std::string desc = e->desc ? e->desc : "";
        if (n == 0) w.inner = desc;
        w.outer = desc;
        if (e->func_name) w.api = e->func_name;
        return 0;
      },
      &walk);
  H5Eclear2(H5E_DEFAULT);
  if (walk.api.empty()) return "";
  std::string text = walk.api + ": " + walk.inner;
  if (!walk.outer.empty() && walk.outer != walk.inner) text += " (" + walk.outer + ")";
  return text;
}

// "HDF5: WHAT failed: REASON": the reason from the error stack, or from the
// system when it refused a write.
[[noreturn]] inline void fail(const std::string& what) {
  const int e = errno;  // set by HDF5's file driver when the system refused a write
  const std::string stack = error_stack_text();
  std::string message = "HDF5: " + what + " failed";
  if (e == ENOSPC || e == EDQUOT || e == EIO || e == EROFS || e == EFBIG)
    message += ": " + std::string(std::strerror(e));
  else if (!stack.empty())
    message += ": " + stack;
  throw RunError(message);
}

class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  /// `what` names the call and its object for the message if `id` is an error.
  H5Handle(hid_t id, Closer closer, const std::string& what = "opening an HDF5 object")
      : id_(id), closer_(closer) {
    if (id_ < 0) fail(what);
  }
  H5Handle(H5Handle&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = -1; }
  H5Handle& operator=(H5Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = o.id_;
      closer_ = o.closer_;
      o.id_ = -1;
    }
    return *this;
  }
  ~H5Handle() { reset(); }
  void reset() {
    if (id_ >= 0 && closer_) closer_(id_);
    id_ = -1;
  }
  hid_t get() const { return id_; }
  operator hid_t() const { return id_; }

 private:
  hid_t id_ = -1;
  Closer closer_ = nullptr;
};

inline void check(herr_t status, const std::string& what) {
  if (status < 0) fail(what);
}

inline void write_string_attribute(hid_t obj, const std::string& name, const std::string& value) {
  H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  check(H5Tset_size(type, value.empty() ? 1 : value.size()), "H5Tset_size");
  check(H5Tset_strpad(type, H5T_STR_NULLTERM), "H5Tset_strpad");
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (H5Aexists(obj, name.c_str()) > 0) check(H5Adelete(obj, name.c_str()), "H5Adelete");
  H5Handle attr(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "H5Acreate2 " + name);
  const std::string padded = value.empty() ? std::string(1, '\0') : value;
  check(H5Awrite(attr, type, padded.data()), "H5Awrite " + name);
}

inline void write_double_attribute(hid_t obj, const std::string& name, double value) {
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (H5Aexists(obj, name.c_str()) > 0) check(H5Adelete(obj, name.c_str()), "H5Adelete");
  H5Handle attr(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                "H5Acreate2 " + name);
  check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &value), "H5Awrite " + name);
}

// A fixed-size dataset of doubles (rows x cols) or ints.
template <typename T>
void write_matrix(hid_t group, const std::string& name, const T* data, hsize_t rows, hsize_t cols, hid_t type) {
  hsize_t dims[2] = {rows, cols};
  H5Handle space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose);
  H5Handle set(H5Dcreate2(group, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
               "H5Dcreate2 " + name);
  if (rows * cols > 0) check(H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite " + name);
}

// The file access of every file seiche writes: the file format of HDF5 1.8
// and later, so that /meta keeps its attributes in dense storage (a resolved
// scene larger than the 64 KiB that compact attribute storage allows, a long
// polygon wall, still fits), and no HDF5 file lock, so that h5py, `seiche
// plot` and ParaView can read a running run up to its last flush. Two runs
// never share a file: the output folder's own lock (.seiche.lock) refuses
// the second.
inline H5Handle file_access() {
  H5Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  check(H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST), "H5Pset_libver_bounds");
  check(H5Pset_file_locking(fapl, false, true), "H5Pset_file_locking");
  return fapl;
}

// The names of the links in `group`, in name order; `what` names the group
// in a message.
inline std::vector<std::string> link_names(hid_t group, const std::string& what) {
  H5G_info_t info;
  check(H5Gget_info(group, &info), "H5Gget_info " + what);
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t n = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    if (n < 0) fail("H5Lget_name_by_idx " + what);
    std::string name(static_cast<std::size_t>(n) + 1, '\0');
    if (H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size(), H5P_DEFAULT) < 0)
      fail("H5Lget_name_by_idx " + what);
    name.resize(static_cast<std::size_t>(n));
    names.push_back(name);
  }
  return names;
}

}  // namespace seiche::h5
