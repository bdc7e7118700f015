#pragma once
// The tank the bench/ schedule counts are tested on (2D or 3D): a 0.6 m box, half of it a
// 0.25 m water column, dp 0.02.
#include <gtest/gtest.h>

#include "bench/neighbour_stats.h"
#include "bench/tank_case.h"

namespace sph::test {

inline bench::TankCase stats_tank(int dim) {
  bench::TankCaseSpec s;
  s.dim = dim;
  s.dp = 0.02;
  s.length = 0.6;
  s.width = dim == 3 ? 0.3 : 0.0;
  s.height = 0.4;
  s.fluid_length = 0.3;
  s.fluid_width = s.width;
  s.fluid_height = 0.25;
  return bench::build_tank_case(s);
}

// fn(case, its independent neighbour count) for the 2D and the 3D tank.
template <class Fn>
void for_each_stats_tank(Fn&& fn) {
  for (int dim : {2, 3}) {
    SCOPED_TRACE(dim);
    const bench::TankCase bc = stats_tank(dim);
    fn(bc, bench::count_neighbours(bc.cd, bc.particles));
  }
}

}  // namespace sph::test
