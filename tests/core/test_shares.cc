// Fixed index shares for parallel loops (core/shares.h): the shares tile
// [0, n) in order, and a team of any size calls every share exactly once.
#include <gtest/gtest.h>

#include <vector>

#include "seiche/core/shares.h"

namespace {

TEST(Shares, TileTheRangeInOrder) {
  for (std::size_t n : {0u, 1u, 5u, 7u, 100u, 13401u})
    for (int k : {1, 2, 3, 8}) {
      std::size_t next = 0;
      for (int s = 0; s < k; ++s) {
        const seiche::IndexRange r = seiche::share_of(n, s, k);
        EXPECT_EQ(r.begin, next) << "n " << n << " shares " << k << " share " << s;
        EXPECT_LE(r.end - r.begin, n / k + 1);
        EXPECT_GE(r.end - r.begin, n / k);
        next = r.end;
      }
      EXPECT_EQ(next, n);
    }
}

TEST(Shares, ATeamOfAnySizeCallsEveryShareOnce) {
  const int n_shares = 5;
  for (int team : {1, 2, 3, 5, 7}) {
    std::vector<int> calls(n_shares, 0);
    for (int thread = 0; thread < team; ++thread)
      seiche::for_own_shares(thread, team, n_shares, [&](int s) { ++calls[static_cast<std::size_t>(s)]; });
    for (int s = 0; s < n_shares; ++s) EXPECT_EQ(calls[static_cast<std::size_t>(s)], 1) << "team " << team;
  }
}

}  // namespace
