// Detection of invaders: SPH particles that entered a structure during the
// step (paper section 2.3: "nodes" invading "lines").
//
// A particle is an invader of a structure if its path over the step (old ->
// trial position) crosses one of the structure's boundary edges while that
// edge moves (old -> trial node positions), or if its trial position lies
// inside the structure's closed boundary. Each invader gets exactly one
// contact:
//   - the edge it crossed first along its path (smallest crossing time s);
//     at an exact tie (entry through a shared vertex) the edge it approaches
//     fastest along its normal, then the lower edge index;
//   - if no crossing was found but the trial position is inside (a particle
//     that started inside), the edge nearest to its trial position.
// With several structures, a crossing beats "inside without crossing", then the
// earliest crossing wins.
//
// Broad phase: a uniform grid over each structure's swept edge bounding boxes.
// Particles are first culled by the structure's inflated bounding box, so
// particles far from every structure cost one box test.
#pragma once

#include <cstddef>
#include <vector>

#include "seiche/coupler/interfaces.h"

namespace seiche::coupling {

/// One invader and the edge it is in contact with (trial state of the step).
struct Contact {
  std::size_t particle = 0;  ///< particle index
  int structure = 0;         ///< index into the structure list given to the detector
  int edge = 0;              ///< index into that structure's boundary_edges()
  int node_a = 0;            ///< boundary node "F" of the edge
  int node_b = 0;            ///< boundary node "S" of the edge
  double eta = 0.0;          ///< Eq. 13 at the trial state, clamped to [0, 1]
  Vec2 normal{0.0, 0.0};     ///< outward unit normal of the edge at the trial state
  double depth = 0.0;        ///< penetration g = -n . (x_trial - x_F) (m); the block closes it
  double s = 0.0;            ///< fraction of the step at which the edge was crossed; 2 if found inside only
  bool operator==(const Contact& o) const {
    return particle == o.particle && structure == o.structure && edge == o.edge;
  }
};

struct DetectionOptions {
  /// A particle starting within this distance (m) on the inner side of an edge
  /// counts as resting on it (a corrected particle lands exactly on the edge,
  /// up to rounding).
  double tolerance = 1e-12;
};

/// Counters of the last detection, for benchmarks and tests.
struct DetectionStats {
  std::size_t n_in_boxes = 0;       ///< particles inside some structure's inflated box
  std::size_t n_pair_tests = 0;     ///< swept point-edge tests made
};

/// Grid broad phase + swept narrow phase. Reuses its buffers between calls.
class ContactDetector {
 public:
  explicit ContactDetector(DetectionOptions options = {}) : options_(options) {}
  /// All invaders of all structures, sorted by particle index.
  void detect(const std::vector<const Structure*>& structures, const ParticleSystem& particles,
              std::vector<Contact>& contacts);
  const DetectionStats& stats() const { return stats_; }
  const DetectionOptions& options() const { return options_; }

 private:
  struct Grid;  // uniform grid of one structure's swept edge boxes
  DetectionOptions options_;
  DetectionStats stats_;
};

/// The same contacts by testing every particle against every edge (for tests).
std::vector<Contact> detect_brute_force(const std::vector<const Structure*>& structures,
                                        const ParticleSystem& particles,
                                        DetectionOptions options = {});

}  // namespace seiche::coupling
