// A model's state between two steps, by name: what `seiche resume` needs to
// continue a run exactly as it would have gone on (docs/output.md,
// "Checkpoints and resume"). Each part puts the arrays its next steps read
// (not its caches) under its own prefix; the checkpoint file stores them as
// they are, so a restored double is the saved one to the bit.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "seiche/core/errors.h"
#include "seiche/core/types.h"

namespace seiche {

class StateArchive {
 public:
  void put(const std::string& key, std::vector<double> values) { values_[key] = std::move(values); }
  void put(const std::string& key, double value) { values_[key] = {value}; }
  void put(const std::string& key, const std::vector<Vec2>& v) {
    std::vector<double> flat;
    flat.reserve(2 * v.size());
    for (const Vec2& p : v) flat.push_back(p.x()), flat.push_back(p.y());
    values_[key] = std::move(flat);
  }
  /// Integers (indices, counts): exact as doubles up to 2^53.
  template <class Int>
  void put_integers(const std::string& key, const std::vector<Int>& v) {
    values_[key] = std::vector<double>(v.begin(), v.end());
  }
  void put_text(const std::string& key, std::string text) { texts_[key] = std::move(text); }

  /// The values under `key`; a checkpoint without it is refused, naming it.
  const std::vector<double>& get(const std::string& key) const {
    const auto it = values_.find(key);
    if (it == values_.end()) throw RunError("the checkpoint has no '" + key + "'");
    return it->second;
  }
  /// `key`'s values, which must number `n` (a check that the scene rebuilt
  /// the model the checkpoint was taken of).
  const std::vector<double>& get(const std::string& key, std::size_t n) const {
    const std::vector<double>& v = get(key);
    if (v.size() != n)
      throw RunError("the checkpoint's '" + key + "' holds " + std::to_string(v.size()) + " values, the scene's model " +
                     std::to_string(n) + ": the scene is not the one the run was started with");
    return v;
  }
  /// A per-entry array that is empty when its option is off: none, or `n`.
  const std::vector<double>& get_none_or(const std::string& key, std::size_t n) const {
    return get(key, get(key).empty() ? 0 : n);
  }
  double scalar(const std::string& key) const { return get(key, 1)[0]; }
  std::vector<Vec2> vec2(const std::string& key, std::size_t n) const {
    const std::vector<double>& f = get(key, 2 * n);
    std::vector<Vec2> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = Vec2(f[2 * i], f[2 * i + 1]);
    return v;
  }
  template <class Int>
  std::vector<Int> integers(const std::string& key, std::size_t n) const {
    const std::vector<double>& f = get(key, n);
    return std::vector<Int>(f.begin(), f.end());
  }
  const std::string& text(const std::string& key) const {
    const auto it = texts_.find(key);
    if (it == texts_.end()) throw RunError("the checkpoint has no '" + key + "'");
    return it->second;
  }

  const std::map<std::string, std::vector<double>>& values() const { return values_; }
  const std::map<std::string, std::string>& texts() const { return texts_; }

 private:
  std::map<std::string, std::vector<double>> values_;
  std::map<std::string, std::string> texts_;
};

/// A run folder's last checkpoint (DIR/checkpoint.h5) and the one before it.
std::string checkpoint_file(const std::string& dir);
std::string previous_checkpoint_file(const std::string& dir);

/// Writes `state` to `path` whole: to `path.tmp`, synced, then renamed over
/// `path` after the previous checkpoint is renamed to `previous` (so the last
/// two are kept and a kill at any moment leaves one that reads).
void write_checkpoint(const std::string& path, const std::string& previous, const StateArchive& state);
/// Reads a checkpoint written by write_checkpoint. Throws RunError naming the
/// file if it cannot be read.
StateArchive read_checkpoint(const std::string& path);

}  // namespace seiche
