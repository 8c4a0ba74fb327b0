// One HDF5 file per run (DIR/run.h5) plus XDMF sidecars for field snapshots.
//
// Layout (docs/output.md):
//   /meta                 attributes: scene (resolved YAML), seiche_version,
//                         git_revision, hdf5_version, dealii_version, start_time,
//                         wall_time_s, status; datasets for derived results, each
//                         with a `units` attribute
//   /timeseries/time      s, one row per recorded step
//   /timeseries/<name>    one 1-D dataset per quantity, `units` attribute
//   /fields/<snapshot>/<k>/{points, quads, <field>...}  `time` attribute
//   DIR/<snapshot>.xdmf   temporal collection that ParaView opens
//
// Rows are kept in memory and appended to chunked, extendible datasets at
// every flush (each `flush_interval_s` of wall time and at the end), followed
// by H5Fflush, so a run that is killed leaves a readable file with everything
// up to the last flush.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "seiche/core/model.h"
#include "seiche/core/types.h"

namespace seiche {

/// A run's claim on its output folder, held for the run's lifetime. Throws
/// InputError (nothing written) when another seiche run holds the folder,
/// when it already holds a run.h5 and `overwrite` is false, or when it
/// cannot be made. Creates the folder and DIR/.seiche.lock (an advisory
/// lock the system releases when the process ends, however it ends).
class OutputFolder {
 public:
  /// fresh: the folder must not hold a run; overwrite: a run in it is
  /// replaced (its sidecars removed); resume: it must hold the run to go on
  /// with, and nothing is removed.
  enum class Mode { fresh, overwrite, resume };
  OutputFolder(const std::string& dir, Mode mode);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

 private:
  int fd_ = -1;
};

class RunWriter final : public TimeSeriesSink, public MetaSink {
 public:
  /// Creates DIR (if needed) and DIR/run.h5 (overwriting), writes /meta basics.
  RunWriter(const std::string& dir, const std::string& resolved_scene, double flush_interval_s = 5.0);
  /// Reopens DIR/run.h5 of a run resumed from `checkpoint` (save_state):
  /// rows and snapshots written after it are dropped, those before it are
  /// read back, and /meta status is `running` again. A checkpoint that
  /// counts more than run.h5 holds is an InputError, before anything changes.
  RunWriter(const std::string& dir, double flush_interval_s, const StateArchive& checkpoint);
  ~RunWriter() override;
  RunWriter(const RunWriter&) = delete;
  RunWriter& operator=(const RunWriter&) = delete;

  /// One row: begin_row(t), put(...) for every series, end_row().
  void begin_row(double time);
  void put(const std::string& name, const std::string& units, double value) override;
  void end_row();

  // MetaSink: derived results and texts under /meta.
  void put(const std::string& key, double value, const std::string& units) override;
  void put_text(const std::string& key, const std::string& value) override;

  /// Write field snapshots at `time` and rewrite the XDMF sidecars.
  void snapshot(const std::vector<Snapshot>& snapshots, double time);

  /// Append buffered rows to the file and H5Fflush. Called automatically by
  /// end_row() every flush_interval_s of wall time.
  void flush();

  /// The writer's part of a checkpoint: its rows and snapshots so far, which
  /// it flushes first, so that run.h5 holds everything the checkpoint counts.
  void save_state(StateArchive& out);

  /// Recorded series so far (for Model::finish and end-of-run analysis).
  const std::vector<double>& times() const;
  std::vector<std::pair<std::string, std::vector<double>>> series() const;
  /// Value of a recorded series by name; empty if absent.
  std::vector<double> series(const std::string& name) const;

  const std::string& directory() const;
  std::string file_path() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

/// HDF5 library version "1.10.8".
std::string hdf5_version();
/// git revision the binary was built from.
std::string git_revision();
/// The time now, UTC, ISO 8601 ("2026-12-24T03:19:36Z").
std::string now_iso8601();

}  // namespace seiche
