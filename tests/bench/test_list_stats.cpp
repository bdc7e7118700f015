// bench/list_stats (what the GPU's neighbour lists would hold) on the stats tanks: the entries
// within 2h are exactly the DBC pass's pairs of bench/neighbour_stats, and the entries within
// 2h + skin and the longest list equal a brute-force count over all particle pairs.
#include <gtest/gtest.h>

#include <algorithm>

#include "bench/list_stats.h"
#include "tests/bench/stats_tank.h"

namespace sph {
namespace {

TEST(ListStats, CountsTheInteractionsCandidatesWithinTheSkin) {
  test::for_each_stats_tank([](const bench::TankCase& bc, const bench::NeighbourStats& ns) {
    const ParticleArrays& p = bc.particles;
    for (double skin : {0.1, 0.2}) {
      SCOPED_TRACE(skin);
      const bench::ListStats s = bench::count_list_entries(bc.cd, p, skin);
      EXPECT_EQ(s.pairs_2h, ns.fluid_pairs + ns.bound_pairs);
      const double radius = 2 * bc.cd.constants.h * (1 + skin);
      uint64_t entries = 0;
      uint32_t longest = 0;
      const auto fluid = [&](size_t k) { return p.type[k] == uint8_t(ParticleType::Fluid); };
      for (size_t i = 0; i < p.size(); ++i) {
        uint32_t count = 0;
        for (size_t j = 0; j < p.size(); ++j)
          count += j != i && (fluid(i) || fluid(j)) && norm2(p.pos[i] - p.pos[j]) < radius * radius;
        entries += count;
        longest = std::max(longest, count);
      }
      EXPECT_EQ(s.particles, p.size());
      EXPECT_EQ(s.entries, entries);
      EXPECT_EQ(s.max_entries, longest);
      EXPECT_GT(s.entries, s.pairs_2h);  // the skin adds candidates
    }
  });
}

}  // namespace
}  // namespace sph
