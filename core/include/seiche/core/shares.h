// Fixed shares of an index range for a parallel loop whose result must not
// depend on the thread team: share t of n is the t-th of n equal index
// ranges, so results gathered share by share come out in index order, as a
// serial sweep's. A team smaller than asked (OpenMP may give fewer threads)
// still covers every share: each thread takes shares thread, thread + team, ...
// Used by the water's wall-image scan (fluid_sph) and the invader detection
// (coupler). OpenMP-free: the caller passes its thread number and team size.
#pragma once

#include <cstddef>

namespace seiche {

/// The indices [begin, end) of share `share` of `n_shares` over [0, n);
/// 0 <= share < n_shares, and n * n_shares fits in a size_t.
struct IndexRange {
  std::size_t begin = 0, end = 0;
};
inline IndexRange share_of(std::size_t n, int share, int n_shares) {
  const auto s = static_cast<std::size_t>(share), k = static_cast<std::size_t>(n_shares);
  return {n * s / k, n * (s + 1) / k};
}

/// Calls body(share) for each share that thread `thread` of a team of `team`
/// threads owns: every share is called once over the team.
template <class Body>
void for_own_shares(int thread, int team, int n_shares, Body&& body) {
  for (int t = thread; t < n_shares; t += team) body(t);
}

}  // namespace seiche
