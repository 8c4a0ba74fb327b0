// HDF5 run file and XDMF sidecars: see output.h. HDF5 handles are wrapped in
// a small RAII type so every exit path closes them.
#include <hdf5.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <map>
#include <sstream>

#include "io_h5.h"
#include "seiche/core/errors.h"
#include "seiche/core/format.h"
#include "seiche/core/output.h"
#include "seiche/core/state.h"
#include "seiche_git_revision.h"  // generated at build time (cmake/git_revision.cmake)

namespace seiche {

using h5::check;
using h5::H5Handle;
using h5::write_double_attribute;
using h5::write_matrix;
using h5::write_string_attribute;

namespace {

struct Series {
  std::string name;
  std::string units;
  std::vector<double> values;
  H5Handle dataset;
  hsize_t written = 0;
};

// The name of snapshot k's group under /fields/<kind>: "000003".
std::string snapshot_index(std::size_t k) {
  char idx[16];
  std::snprintf(idx, sizeof idx, "%06zu", k);
  return idx;
}

struct SnapshotRecord {
  std::string group;
  double time;
  std::size_t n_points;
  std::size_t n_quads;
  std::vector<std::pair<std::string, int>> point_fields;  // name, components
  std::vector<std::pair<std::string, int>> cell_fields;
};

}  // namespace

struct RunWriter::Impl {
  std::string dir;
  H5Handle file;
  H5Handle meta;
  H5Handle timeseries;
  H5Handle fields;
  Series time;
  std::vector<Series> series;
  std::map<std::string, std::size_t> index;
  bool first_row_done = false;
  bool in_row = false;
  std::size_t put_cursor = 0;
  double flush_interval_s = 5.0;
  std::chrono::steady_clock::time_point last_flush = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::map<std::string, std::vector<SnapshotRecord>> snapshots;  // by snapshot name

  static constexpr hsize_t kChunk = 4096;  // values per chunk of a time series

  // A resumed run's series: its first `rows` values read back (nothing is
  // changed yet: cut_series() cuts off what was flushed after the checkpoint).
  void reopen_series(Series& s, hsize_t rows) {
    s.dataset = H5Handle(H5Dopen2(timeseries, s.name.c_str(), H5P_DEFAULT), H5Dclose, "H5Dopen2 /timeseries/" + s.name);
    H5Handle space(H5Dget_space(s.dataset), H5Sclose);
    hsize_t n = 0;
    if (H5Sget_simple_extent_dims(space, &n, nullptr) != 1) h5::fail("H5Sget_simple_extent_dims /timeseries/" + s.name);
    if (n < rows)
      throw InputError("resume: run.h5 holds " + std::to_string(n) + " rows of '" + s.name + "', the checkpoint counts " +
                     std::to_string(rows));
    s.values.resize(rows);
    if (rows > 0) {
      hsize_t start[1] = {0}, count[1] = {rows};
      check(H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr), "H5Sselect_hyperslab");
      H5Handle memspace(H5Screate_simple(1, count, nullptr), H5Sclose);
      check(H5Dread(s.dataset, H5T_NATIVE_DOUBLE, memspace, space, H5P_DEFAULT, s.values.data()),
            "H5Dread /timeseries/" + s.name);
    }
    s.written = rows;
  }
  // The rows every series holds on disk, as /timeseries' `rows` attribute,
  // written after the flush that put them there and flushed itself: HDF5
  // may write a dataset's new extent before H5Fflush (its metadata cache
  // evicts when full), so a kill inside a flush can leave some series
  // longer than others; a reader takes `rows` of each (docs/output.md).
  // Written in place, so a kill never finds the attribute missing.
  void commit_rows() {
    const double rows = static_cast<double>(time.written);
    if (H5Aexists(timeseries, "rows") > 0) {
      H5Handle attr(H5Aopen(timeseries, "rows", H5P_DEFAULT), H5Aclose, "H5Aopen /timeseries rows");
      check(H5Awrite(attr, H5T_NATIVE_DOUBLE, &rows), "H5Awrite /timeseries rows");
    } else {
      write_double_attribute(timeseries, "rows", rows);
    }
    check(H5Fflush(file, H5F_SCOPE_GLOBAL), "H5Fflush");
  }
  void cut_series(Series& s) {
    hsize_t size[1] = {s.written};
    check(H5Dset_extent(s.dataset, size), "H5Dset_extent /timeseries/" + s.name);
  }

  // Components a field is stored with: 2D vectors get a zero z, so that
  // ParaView reads them as vectors.
  static int stored_components(const Field& f) { return f.n_components == 2 ? 3 : f.n_components; }

  // Stops the run before a write the disk cannot hold: HDF5 that runs out of
  // space halfway through a flush leaves a file whose last records do not
  // read back. `bytes` is what the write allocates; the margin keeps room
  // for the status the failed run still writes.
  void ensure_space(double bytes, const char* what) const {
    struct statvfs fs {};
    if (statvfs(dir.c_str(), &fs) != 0) return;  // cannot tell: let HDF5 report it
    const double free_bytes = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
    const double need = 1.5 * bytes + 64.0 * 1024.0;
    if (free_bytes >= need) return;
    std::ostringstream os;
    os << "the disk holding '" << dir << "' is full: " << static_cast<long>(free_bytes / 1024) << " KiB free, "
       << what << " needs about " << static_cast<long>(need / 1024) << " KiB; "
       << (file.get() >= 0 ? "stopped before writing it, so run.h5 keeps every row flushed until now"
                           : "nothing was written");
    throw RunError(os.str());
  }

  // What appending the buffered rows allocates: the new chunks plus their index.
  double pending_bytes() const {
    double b = 0.0;
    const auto series_bytes = [&](const Series& x) {
      const hsize_t n = x.values.size();
      if (n == x.written) return;
      const hsize_t chunks = (n + kChunk - 1) / kChunk - (x.written + kChunk - 1) / kChunk;
      b += static_cast<double>(chunks) * kChunk * sizeof(double) + 1024.0;
    };
    series_bytes(time);
    for (const auto& x : series) series_bytes(x);
    return b;
  }

  void create_dataset(Series& s) {
    hsize_t dims[1] = {0};
    hsize_t maxdims[1] = {H5S_UNLIMITED};
    H5Handle space(H5Screate_simple(1, dims, maxdims), H5Sclose);
    H5Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    hsize_t chunk[1] = {kChunk};
    check(H5Pset_chunk(plist, 1, chunk), "H5Pset_chunk");
    s.dataset = H5Handle(H5Dcreate2(timeseries, s.name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, plist,
                                    H5P_DEFAULT), H5Dclose, "H5Dcreate2 /timeseries/" + s.name);
    write_string_attribute(s.dataset, "units", s.units);
  }

  void append(Series& s) {
    const hsize_t n = s.values.size();
    if (n == s.written) return;
    hsize_t newsize[1] = {n};
    check(H5Dset_extent(s.dataset, newsize), "H5Dset_extent " + s.name);
    H5Handle filespace(H5Dget_space(s.dataset), H5Sclose);
    hsize_t start[1] = {s.written};
    hsize_t count[1] = {n - s.written};
    check(H5Sselect_hyperslab(filespace, H5S_SELECT_SET, start, nullptr, count, nullptr), "H5Sselect_hyperslab");
    H5Handle memspace(H5Screate_simple(1, count, nullptr), H5Sclose);
    check(H5Dwrite(s.dataset, H5T_NATIVE_DOUBLE, memspace, filespace, H5P_DEFAULT, s.values.data() + s.written),
          "H5Dwrite " + s.name);
    s.written = n;
  }

  // Written whole to a temporary file and renamed over the old one, after
  // the HDF5 flush that holds its snapshots: a reader (or a kill) never sees
  // a truncated sidecar, nor one that lists a snapshot run.h5 lacks.
  void write_xdmf(const std::string& name) const {
    const std::string path = dir + "/" + name + ".xdmf", tmp = path + ".tmp";
    {
      std::ofstream x(tmp);
      write_xdmf_text(x, name);
      x.flush();
      if (!x) {
        const int e = errno;
        std::remove(tmp.c_str());
        throw RunError("cannot write '" + tmp + "': " + std::strerror(e));
      }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw RunError("cannot replace '" + path + "': " + std::strerror(errno));
  }

  void write_xdmf_text(std::ostream& x, const std::string& name) const {
    const auto& records = snapshots.at(name);
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"" << name << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& r : records) {
      const std::string h5 = "run.h5:" + r.group;
      x << "   <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
        << "    <Time Value=\"" << format_exact(r.time) << "\"/>\n";  // exactly as run.h5 holds it
      if (r.n_quads > 0) {
        x << "    <Topology TopologyType=\"Quadrilateral\" NumberOfElements=\"" << r.n_quads << "\">\n"
          << "     <DataItem Dimensions=\"" << r.n_quads << " 4\" NumberType=\"Int\" Format=\"HDF\">" << h5
          << "/quads</DataItem>\n    </Topology>\n";
      } else {
        x << "    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << r.n_points
          << "\" NodesPerElement=\"1\">\n     <DataItem Dimensions=\"" << r.n_points
          << "\" NumberType=\"Int\" Format=\"HDF\">" << h5 << "/vertices</DataItem>\n    </Topology>\n";
      }
      x << "    <Geometry GeometryType=\"XY\">\n     <DataItem Dimensions=\"" << r.n_points
        << " 2\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << "/points</DataItem>\n"
        << "    </Geometry>\n";
      const auto attribute = [&](const std::pair<std::string, int>& f, const char* center, std::size_t n) {
        // 2D vectors were padded to 3 components; 9 components are a 3 x 3
        // tensor, row-major (the plate's stress); others a Matrix of n x k.
        const char* type = f.second == 1 ? "Scalar" : f.second == 3 ? "Vector" : f.second == 9 ? "Tensor" : "Matrix";
        x << "    <Attribute Name=\"" << f.first << "\" AttributeType=\"" << type << "\" Center=\"" << center
          << "\">\n     <DataItem Dimensions=\"" << n;
        if (f.second > 1) x << " " << f.second;
        x << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << "/" << f.first
          << "</DataItem>\n    </Attribute>\n";
      };
      for (const auto& f : r.point_fields) attribute(f, "Node", r.n_points);
      for (const auto& f : r.cell_fields) attribute(f, "Cell", r.n_quads);
      x << "   </Grid>\n";
    }
    x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  }
};

RunWriter::RunWriter(const std::string& dir, const std::string& resolved_scene, double flush_interval_s)
    : impl_(std::make_unique<Impl>()) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw RunError("cannot create the output folder '" + dir + "': " + ec.message());
  impl_->dir = dir;
  impl_->flush_interval_s = flush_interval_s;
  impl_->ensure_space(static_cast<double>(resolved_scene.size()) + 64.0 * 1024.0, "creating run.h5");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const H5Handle fapl = h5::file_access();
  impl_->file = H5Handle(H5Fcreate(file_path().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose,
                         "H5Fcreate " + file_path());
  H5Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  check(H5Pset_attr_phase_change(gcpl, 0, 0), "H5Pset_attr_phase_change");
  impl_->meta = H5Handle(H5Gcreate2(impl_->file, "/meta", H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
  impl_->timeseries =
      H5Handle(H5Gcreate2(impl_->file, "/timeseries", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  impl_->fields = H5Handle(H5Gcreate2(impl_->file, "/fields", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  write_string_attribute(impl_->meta, "scene", resolved_scene);
  write_string_attribute(impl_->meta, "seiche_version", SEICHE_VERSION);
  write_string_attribute(impl_->meta, "git_revision", git_revision());
  write_string_attribute(impl_->meta, "hdf5_version", hdf5_version());
  write_string_attribute(impl_->meta, "start_time", now_iso8601());
  write_string_attribute(impl_->meta, "status", "running");
  impl_->time.name = "time";
  impl_->time.units = "s";
  impl_->create_dataset(impl_->time);
  impl_->commit_rows();  // rows 0, and the new file flushed
}

namespace {
// One snapshot record per line: name, group, time, points, quads, then the
// point and the cell fields as name:components lists (',' between).
std::string fields_text(const std::vector<std::pair<std::string, int>>& fields) {
  std::string t;
  for (const auto& [name, c] : fields) t += (t.empty() ? "" : ",") + name + ":" + std::to_string(c);
  return t.empty() ? "-" : t;
}
std::vector<std::pair<std::string, int>> parse_fields(const std::string& t) {
  std::vector<std::pair<std::string, int>> out;
  if (t == "-") return out;
  std::stringstream ss(t);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto colon = item.rfind(':');
    if (colon == std::string::npos) throw RunError("the checkpoint's snapshot field '" + item + "' has no components");
    out.emplace_back(item.substr(0, colon), std::stoi(item.substr(colon + 1)));
  }
  return out;
}
}  // namespace

void RunWriter::save_state(StateArchive& out) {
  SEICHE_CHECK(!impl_->in_row, "a checkpoint is taken between rows");
  flush();
  const auto& I = *impl_;
  out.put("writer.rows", static_cast<double>(I.time.values.size()));
  std::string series;
  for (const auto& s : I.series) series += s.name + "\t" + s.units + "\n";
  out.put_text("writer.series", series);
  std::ostringstream snaps;
  snaps.precision(17);
  for (const auto& [name, records] : I.snapshots)
    for (const auto& r : records)
      snaps << name << "\t" << r.group << "\t" << r.time << "\t" << r.n_points << "\t" << r.n_quads << "\t"
            << fields_text(r.point_fields) << "\t" << fields_text(r.cell_fields) << "\n";
  out.put_text("writer.snapshots", snaps.str());
}

RunWriter::RunWriter(const std::string& dir, double flush_interval_s, const StateArchive& checkpoint)
    : impl_(std::make_unique<Impl>()) {
  auto& I = *impl_;
  I.dir = dir;
  I.flush_interval_s = flush_interval_s;
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  // First everything is read and checked against the checkpoint; only then
  // is run.h5 changed, so a checkpoint that does not fit leaves it as it was.
  const hsize_t rows = static_cast<hsize_t>(checkpoint.scalar("writer.rows"));
  std::vector<std::pair<std::string, std::string>> names;  // series, units
  {
    std::stringstream ss(checkpoint.text("writer.series"));
    for (std::string line; std::getline(ss, line);) {
      const auto tab = line.find('\t');
      names.emplace_back(line.substr(0, tab), tab == std::string::npos ? "" : line.substr(tab + 1));
    }
  }
  {
    std::stringstream ss(checkpoint.text("writer.snapshots"));
    for (std::string line; std::getline(ss, line);) {
      std::stringstream ls(line);
      std::string f[7];
      for (auto& x : f) std::getline(ls, x, '\t');
      try {
        I.snapshots[f[0]].push_back({f[1], std::stod(f[2]), static_cast<std::size_t>(std::stoull(f[3])),
                                     static_cast<std::size_t>(std::stoull(f[4])), parse_fields(f[5]),
                                     parse_fields(f[6])});
      } catch (const std::logic_error&) {
        throw InputError("resume: the checkpoint's snapshot record '" + line + "' does not read");
      }
    }
  }
  const H5Handle fapl = h5::file_access();
  I.file = H5Handle(H5Fopen(file_path().c_str(), H5F_ACC_RDWR, fapl), H5Fclose, "H5Fopen " + file_path());
  I.meta = H5Handle(H5Gopen2(I.file, "/meta", H5P_DEFAULT), H5Gclose, "H5Gopen2 /meta");
  I.timeseries = H5Handle(H5Gopen2(I.file, "/timeseries", H5P_DEFAULT), H5Gclose, "H5Gopen2 /timeseries");
  I.fields = H5Handle(H5Gopen2(I.file, "/fields", H5P_DEFAULT), H5Gclose, "H5Gopen2 /fields");
  I.time.name = "time";
  I.time.units = "s";
  I.reopen_series(I.time, rows);
  for (const auto& [name, units] : names) {
    Series s;
    s.name = name;
    s.units = units;
    I.reopen_series(s, rows);
    I.index[s.name] = I.series.size();
    I.series.push_back(std::move(s));
  }
  I.first_row_done = rows > 0;
  for (const auto& [kind, records] : I.snapshots)
    for (const auto& r : records)
      if (H5Lexists(I.file, r.group.c_str(), H5P_DEFAULT) <= 0)
        throw InputError("resume: run.h5 has no snapshot " + r.group + ", which the checkpoint counts");
  // Now the rows and snapshots written after the checkpoint are dropped:
  // /fields/<kind>/<k> for k at or past the checkpoint's count of <kind>.
  // The row count first, so a kill while the series are cut finds none
  // shorter than it.
  I.commit_rows();
  I.cut_series(I.time);
  for (auto& s : I.series) I.cut_series(s);
  for (const std::string& kind : h5::link_names(I.fields, "/fields")) {
    const auto it = I.snapshots.find(kind);
    const std::size_t keep = it == I.snapshots.end() ? 0 : it->second.size();
    H5Handle g(H5Gopen2(I.fields, kind.c_str(), H5P_DEFAULT), H5Gclose, "H5Gopen2 /fields/" + kind);
    for (std::size_t k = keep;; ++k) {
      const std::string idx = snapshot_index(k);
      if (H5Lexists(g, idx.c_str(), H5P_DEFAULT) <= 0) break;
      check(H5Ldelete(g, idx.c_str(), H5P_DEFAULT), "H5Ldelete /fields/" + kind + "/" + idx);
    }
  }
  write_string_attribute(I.meta, "status", "running");
  check(H5Fflush(I.file, H5F_SCOPE_GLOBAL), "H5Fflush");
  for (const auto& [name, records] : I.snapshots) I.write_xdmf(name);
}

RunWriter::~RunWriter() {
  try {
    flush();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - impl_->start).count();
    write_double_attribute(impl_->meta, "wall_time_s", wall);
    H5Fflush(impl_->file, H5F_SCOPE_GLOBAL);
  } catch (...) {
    // Destructors must not throw; the file keeps what the last flush wrote.
  }
}

void RunWriter::begin_row(double time) {
  SEICHE_CHECK(!impl_->in_row, "begin_row called twice");
  impl_->in_row = true;
  impl_->put_cursor = 0;
  impl_->time.values.push_back(time);
}

void RunWriter::put(const std::string& name, const std::string& units, double value) {
  SEICHE_CHECK(impl_->in_row, "put outside a row");
  auto& I = *impl_;
  if (!I.first_row_done) {
    if (I.index.count(name)) throw RunError("time series '" + name + "' put twice in one row");
    Series s;
    s.name = name;
    s.units = units;
    I.create_dataset(s);
    I.index[name] = I.series.size();
    I.series.push_back(std::move(s));
  }
  // Same order on every row: the cursor makes the common case a direct hit.
  std::size_t k = I.put_cursor;
  if (k >= I.series.size() || I.series[k].name != name) {
    const auto it = I.index.find(name);
    if (it == I.index.end()) throw RunError("time series '" + name + "' appeared after the first row");
    k = it->second;
  }
  I.series[k].values.push_back(value);
  I.put_cursor = k + 1;
}

void RunWriter::end_row() {
  auto& I = *impl_;
  SEICHE_CHECK(I.in_row, "end_row without begin_row");
  I.in_row = false;
  I.first_row_done = true;
  const std::size_t n = I.time.values.size();
  for (auto& s : I.series) {
    if (s.values.size() != n) throw RunError("time series '" + s.name + "' was not put on every row");
  }
  const auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - I.last_flush).count() >= I.flush_interval_s) flush();
}

void RunWriter::flush() {
  auto& I = *impl_;
  I.ensure_space(I.pending_bytes(), "writing the buffered rows");
  I.append(I.time);
  for (auto& s : I.series) I.append(s);
  check(H5Fflush(I.file, H5F_SCOPE_GLOBAL), "H5Fflush");
  I.commit_rows();
  I.last_flush = std::chrono::steady_clock::now();
}

void RunWriter::put(const std::string& key, double value, const std::string& units) {
  auto& I = *impl_;
  // A result is a dataset, or a text attribute saying why it is missing;
  // either replaces the other (a resumed run measures again).
  if (H5Lexists(I.meta, key.c_str(), H5P_DEFAULT) > 0) check(H5Ldelete(I.meta, key.c_str(), H5P_DEFAULT), "H5Ldelete");
  if (H5Aexists(I.meta, key.c_str()) > 0) check(H5Adelete(I.meta, key.c_str()), "H5Adelete " + key);
  H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  H5Handle set(H5Dcreate2(I.meta, key.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose);
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value), "H5Dwrite " + key);
  write_string_attribute(set, "units", units);
  check(H5Fflush(I.file, H5F_SCOPE_GLOBAL), "H5Fflush");
}

void RunWriter::put_text(const std::string& key, const std::string& value) {
  if (H5Lexists(impl_->meta, key.c_str(), H5P_DEFAULT) > 0)
    check(H5Ldelete(impl_->meta, key.c_str(), H5P_DEFAULT), "H5Ldelete " + key);
  write_string_attribute(impl_->meta, key, value);
  check(H5Fflush(impl_->file, H5F_SCOPE_GLOBAL), "H5Fflush");
}

void RunWriter::snapshot(const std::vector<Snapshot>& snapshots, double time) {
  auto& I = *impl_;
  double bytes = 0.0;
  for (const Snapshot& s : snapshots) {
    std::size_t values = 2 * s.points.size() + (s.quads.empty() ? s.points.size() : 4 * s.quads.size());
    for (const Field& f : s.point_fields) values += Impl::stored_components(f) * s.points.size();
    for (const Field& f : s.cell_fields) values += Impl::stored_components(f) * s.quads.size();
    bytes += 8.0 * static_cast<double>(values) + 4096.0 * (3 + s.point_fields.size() + s.cell_fields.size());
  }
  I.ensure_space(bytes, "the snapshot");
  for (const Snapshot& s : snapshots) {
    auto& records = I.snapshots[s.name];
    const std::string base = "/fields/" + s.name;
    if (records.empty() && H5Lexists(I.fields, s.name.c_str(), H5P_DEFAULT) <= 0) {
      H5Handle g(H5Gcreate2(I.file, base.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    }
    const std::string path = base + "/" + snapshot_index(records.size());
    H5Handle g(H5Gcreate2(I.file, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    write_double_attribute(g, "time", time);
    std::vector<double> pts;
    pts.reserve(2 * s.points.size());
    for (const auto& p : s.points) {
      pts.push_back(p[0]);
      pts.push_back(p[1]);
    }
    write_matrix(g.get(), "points", pts.data(), s.points.size(), 2, H5T_NATIVE_DOUBLE);
    SnapshotRecord rec{path, time, s.points.size(), s.quads.size(), {}, {}};
    if (!s.quads.empty()) {
      std::vector<int> q;
      q.reserve(4 * s.quads.size());
      for (const auto& c : s.quads) q.insert(q.end(), c.begin(), c.end());
      write_matrix(g.get(), "quads", q.data(), s.quads.size(), 4, H5T_NATIVE_INT);
    } else {
      // A point cloud's cells are its points, one vertex each: the XDMF
      // topology needs them listed (ParaView draws them, meshio reads them).
      std::vector<int> v(s.points.size());
      std::iota(v.begin(), v.end(), 0);
      write_matrix(g.get(), "vertices", v.data(), v.size(), 1, H5T_NATIVE_INT);
    }
    const auto write_fields = [&](const std::vector<Field>& fields, std::size_t n,
                                  std::vector<std::pair<std::string, int>>& out) {
      for (const Field& f : fields) {
        if (f.data.size() != n * static_cast<std::size_t>(f.n_components))
          throw RunError("snapshot '" + s.name + "' field '" + f.name + "' has " + std::to_string(f.data.size()) +
                         " values, expected " + std::to_string(n * f.n_components));
        // ParaView reads vectors with 3 components: 2D vectors get a zero z.
        if (f.n_components == 2) {
          std::vector<double> padded(3 * n, 0.0);
          for (std::size_t i = 0; i < n; ++i) {
            padded[3 * i] = f.data[2 * i];
            padded[3 * i + 1] = f.data[2 * i + 1];
          }
          write_matrix(g.get(), f.name, padded.data(), n, 3, H5T_NATIVE_DOUBLE);
        } else {
          write_matrix(g.get(), f.name, f.data.data(), n, static_cast<hsize_t>(f.n_components), H5T_NATIVE_DOUBLE);
        }
        H5Handle set(H5Dopen2(g, f.name.c_str(), H5P_DEFAULT), H5Dclose);
        write_string_attribute(set, "units", f.units);
        out.emplace_back(f.name, Impl::stored_components(f));
      }
    };
    write_fields(s.point_fields, s.points.size(), rec.point_fields);
    write_fields(s.cell_fields, s.quads.size(), rec.cell_fields);
    records.push_back(rec);
  }
  check(H5Fflush(I.file, H5F_SCOPE_GLOBAL), "H5Fflush");
  for (const Snapshot& s : snapshots) I.write_xdmf(s.name);
}

const std::vector<double>& RunWriter::times() const { return impl_->time.values; }

std::vector<std::pair<std::string, std::vector<double>>> RunWriter::series() const {
  std::vector<std::pair<std::string, std::vector<double>>> out;
  for (const auto& s : impl_->series) out.emplace_back(s.name, s.values);
  return out;
}

std::vector<double> RunWriter::series(const std::string& name) const {
  const auto it = impl_->index.find(name);
  return it == impl_->index.end() ? std::vector<double>{} : impl_->series[it->second].values;
}

const std::string& RunWriter::directory() const { return impl_->dir; }
std::string RunWriter::file_path() const { return impl_->dir + "/run.h5"; }

std::string hdf5_version() {
  unsigned maj = 0, min = 0, rel = 0;
  H5get_libversion(&maj, &min, &rel);
  return std::to_string(maj) + "." + std::to_string(min) + "." + std::to_string(rel);
}

std::string git_revision() { return SEICHE_GIT_REVISION; }

std::string now_iso8601() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace seiche
