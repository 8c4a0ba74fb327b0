// The one interface the application's time loop drives. A dry plate, a
// sloshing fluid and a coupled system each implement it, so the loop (time
// stepping, output, progress) is written once, in app/.
#pragma once

#include <cctype>
#include <functional>
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "seiche/core/types.h"

namespace seiche {

class StateArchive;  // state.h

/// The suffix of a structure's time-series names: none for the first
/// structure (`tip_displacement_x`), `_<name>` for the others
/// (`tip_displacement_x_gate`). Plates and the coupler's per-structure
/// series use the same rule.
inline std::string series_suffix(std::size_t index, const std::string& name) {
  return index == 0 ? std::string() : "_" + name;
}

/// A name that may become part of a time-series name (structures, gauges,
/// probes, monitors): letters, digits and '_', not empty.
inline bool valid_series_name(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

/// Receives one row of the time series. The same names, in the same order,
/// must be put on every row; units are taken from the first row.
class TimeSeriesSink {
 public:
  virtual ~TimeSeriesSink() = default;
  virtual void put(const std::string& name, const std::string& units, double value) = 0;
};

/// Receives derived results for /meta (a measured period, a particle count).
class MetaSink {
 public:
  virtual ~MetaSink() = default;
  virtual void put(const std::string& key, double value, const std::string& units) = 0;
  virtual void put_text(const std::string& key, const std::string& value) = 0;
};

class Model {
 public:
  virtual ~Model() = default;
  /// Called once by the runner before the first record and step: a model may
  /// bring its initial state to rest here (fluid.settle_time).
  virtual void start() {}
  /// Where start() reports a preparation that takes time (the water's
  /// settling): seconds done of the total, and the steps taken. The runner
  /// shows it as a progress line; a model whose start is quick ignores it.
  using StartProgress = std::function<void(double done, double total, long steps)>;
  virtual void set_start_progress(StartProgress progress) { (void)progress; }
  /// Largest time step this model allows at its current state (s); +inf if none.
  virtual double stable_dt() const = 0;
  /// Advance from t to t + dt. Throws RunError (what, where, when) on failure.
  virtual void step(double t, double dt) = 0;
  /// One row of time series at the current state (time is written by the caller).
  virtual void record(TimeSeriesSink& out) const = 0;
  /// Field snapshots of the current state (plate mesh, particles, ...).
  virtual std::vector<Snapshot> snapshots() const = 0;
  /// Derived numbers for `seiche check` (element, node, particle counts, dt limits).
  virtual void describe(std::ostream& os) const = 0;
  /// Called once after the last step (or after a failure) with the recorded
  /// time series available through the sink's owner; puts derived results.
  virtual void finish(MetaSink& meta, const std::vector<double>& time,
                      const std::vector<std::pair<std::string, std::vector<double>>>& series) const {
    (void)meta; (void)time; (void)series;
  }
  /// Between two steps: puts under `prefix` everything the next steps read
  /// (`seiche resume`, state.h); restore_state() sets it back on a model the
  /// same scene built, so that the run goes on to the bit as it would have.
  /// A model that cannot be checkpointed says so (RunError).
  virtual void save_state(StateArchive& out, const std::string& prefix) const;
  virtual void restore_state(const StateArchive& in, const std::string& prefix);
};

}  // namespace seiche
