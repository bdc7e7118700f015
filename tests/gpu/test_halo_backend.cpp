// What several MPI ranks need of a rank's backend (solver/halo_backend.h), on the CPU and on the
// GPU (skipped without one): halo copies are neighbours only, not integrated, downloaded, counted
// or reported; their states travel in bulk by index. The 2D dam break (DBC) split at the column's
// middle: the fluid left of it owned, with a speed field v_x = u0 (1 + x / a); everything right of
// it a halo copy at 1 m/s, so that counting, integrating or downloading a copy shows in each check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <ostream>
#include <set>
#include <unordered_map>

#include "backend_steps.h"
#include "comparison_cases.h"
#include "solver/halo_backend.h"
#include "solver/mpi/particle_record.h"

namespace sph {

// gtest's name for the parameter (ADL: in DeviceKind's namespace).
void PrintTo(DeviceKind k, std::ostream* os) { *os << (k == DeviceKind::Cpu ? "cpu" : "gpu"); }

namespace test {
namespace {

constexpr double kU0 = 0.1, kHaloSpeed = 1.0, kDt = 1e-4;

struct SplitCase {
  BuiltCase bc;
  ParticleArrays p;  // owned first, then the halo copies
  size_t owned = 0;
  double cut = 0;
};

SplitCase split_dam_break() {
  SplitCase s{dam_break_case(), {}, 0, 0};
  const ParticleArrays& all = s.bc.particles;
  double lo = 1e300, hi = -1e300;
  for (size_t i = 0; i < all.size(); ++i)
    if (all.type[i] == uint8_t(ParticleType::Fluid)) lo = std::min(lo, all.pos[i].x), hi = std::max(hi, all.pos[i].x);
  s.cut = 0.5 * (lo + hi);
  const mpi::RecordLayout layout = mpi::layout_of(all);
  s.p = mpi::empty_arrays(layout, all.size());
  for (int halo = 0; halo < 2; ++halo)
    for (size_t i = 0; i < all.size(); ++i)
      if ((all.pos[i].x >= s.cut) == bool(halo)) {
        mpi::append(s.p, mpi::pack(all, i), layout);
        const size_t k = s.p.size() - 1;
        if (s.p.type[k] == uint8_t(ParticleType::Fluid))
          s.p.vel[k] = Vec3f(float(halo ? kHaloSpeed : kU0 * (1 + s.p.pos[k].x / 0.1)), 0.f, 0.f);
        s.owned += !halo;
      }
  return s;
}

class HaloBackends : public ::testing::TestWithParam<DeviceKind> {
 protected:
  void SetUp() override {
    if (GetParam() == DeviceKind::Gpu && !gpu_backend_available())
      GTEST_SKIP() << "no CUDA device (or no CUDA backend in this build)";
    s_ = split_dam_break();
    b_ = make_halo_backend(GetParam());
    b_->setup(backend_setup_for(s_.bc.cd, NeighbourListMode::Off));
    b_->upload_with_halo(s_.p, s_.owned);
    for (size_t k = s_.owned; k < s_.p.size(); ++k) halo_ids_.insert(s_.p.id[k]);
  }
  // The backend's (b_'s unless given) current indices of the halo copies, and their ids in the same order.
  std::vector<uint32_t> halo_indices(std::vector<uint32_t>* ids = nullptr, HaloBackend* b = nullptr) {
    std::vector<uint32_t> index;
    const std::vector<uint32_t>& cur = (b ? b : b_.get())->current_ids();
    for (size_t i = 0; i < cur.size(); ++i)
      if (halo_ids_.count(cur[i])) {
        index.push_back(uint32_t(i));
        if (ids) ids->push_back(cur[i]);
      }
    return index;
  }
  // Where each id lies in the uploaded arrays.
  size_t uploaded(uint32_t id) const {
    for (size_t k = 0; k < s_.p.size(); ++k)
      if (s_.p.id[k] == id) return k;
    return s_.p.size();
  }
  // Positions: float offsets from the cell (2h) origin, a few ulps of 2h (6e-10 m here).
  double pos_tol() const { return 4 * std::ldexp(2.0 * s_.bc.cd.constants.h, -24); }

  SplitCase s_;
  std::unique_ptr<HaloBackend> b_;
  std::set<uint32_t> halo_ids_;
};

TEST_P(HaloBackends, CopiesAreNeighboursOnly) {
  ASSERT_GT(s_.owned, 0u);
  ASSERT_GT(halo_ids_.size(), 0u);
  EXPECT_EQ(b_->size(), s_.owned);
  b_->build_neighbours();
  const InteractionResult r = b_->interact();
  // The owned fluid's largest speed, not the copies' 1 m/s.
  float owned_max = 0;
  for (size_t k = 0; k < s_.owned; ++k)
    if (s_.p.type[k] == uint8_t(ParticleType::Fluid)) owned_max = std::max(owned_max, norm(s_.p.vel[k]));
  EXPECT_NEAR(r.reductions.max_vel, owned_max, 1e-6 * owned_max);
  EXPECT_EQ(r.flagged, 0u);

  std::vector<uint32_t> ids;
  const std::vector<uint32_t> index = halo_indices(&ids);
  ASSERT_EQ(index.size(), halo_ids_.size());
  std::vector<HaloState> before;
  b_->halo_states(index, before);
  for (size_t k = 0; k < index.size(); ++k) {
    const size_t u = uploaded(ids[k]);
    ASSERT_LT(u, s_.p.size());
    EXPECT_LE(norm(before[k].pos - s_.p.pos[u]), pos_tol()) << "id " << ids[k];
    EXPECT_EQ(before[k].vel, s_.p.vel[u]);
    EXPECT_EQ(before[k].rho, s_.p.rho[u]);
  }

  b_->symplectic_predictor(kDt, nullptr, 0);
  // x^{n+1/2} = x^n + v dt / 2: the owned particles' largest step along x is the fastest owned
  // fluid's; a copy moved at 1 m/s would show 10 times more.
  EXPECT_NEAR(b_->max_owned_displacement(0), 0.5 * kDt * owned_max, 2 * pos_tol());
  std::vector<HaloState> after;
  b_->halo_states(halo_indices(), after);
  ASSERT_EQ(after.size(), before.size());
  for (size_t k = 0; k < after.size(); ++k) EXPECT_EQ(after[k].pos, before[k].pos) << "a halo copy was integrated";

  ParticleArrays down;
  b_->download(down);
  EXPECT_EQ(down.size(), s_.owned);
  for (uint32_t id : down.id) EXPECT_EQ(halo_ids_.count(id), 0u) << "halo copy " << id << " downloaded";
}

// The in-place exchange's candidates (owned_near_faces): the owned particles outside a band along
// x, in index order, with their coordinates, against a brute force over the owned particles'
// records (copy_records), after a sort has put them in cell order.
TEST_P(HaloBackends, NearFacesAreTheOwnedOutsideTheBand) {
  b_->build_neighbours();
  std::vector<uint32_t> owned;
  const std::vector<uint32_t>& cur = b_->current_ids();
  for (size_t i = 0; i < cur.size(); ++i)
    if (!halo_ids_.count(cur[i])) owned.push_back(uint32_t(i));
  ASSERT_EQ(owned.size(), s_.owned);
  std::vector<mpi::ParticleRecord> copies;
  b_->copy_records(owned, copies);
  ASSERT_EQ(copies.size(), owned.size());
  // The records are what download() gives (Symplectic: the previous state is the current one).
  ParticleArrays down;
  b_->download(down);
  std::unordered_map<uint32_t, size_t> at;
  for (size_t k = 0; k < down.size(); ++k) at[down.id[k]] = k;
  for (size_t k = 0; k < copies.size(); ++k) {
    const mpi::ParticleRecord& r = copies[k];
    ASSERT_EQ(r.id, cur[owned[k]]);
    ASSERT_TRUE(at.count(r.id)) << "id " << r.id;
    const size_t d = at[r.id];
    EXPECT_EQ(r.pos, down.pos[d]);
    EXPECT_EQ(r.vel, down.vel[d]);
    EXPECT_EQ(r.rho, down.rho[d]);
    EXPECT_EQ(r.type, down.type[d]);
    EXPECT_EQ(r.mk, down.mk[d]);
    EXPECT_EQ(r.vel_prev, r.vel);
    EXPECT_EQ(r.rho_prev, r.rho);
    EXPECT_EQ(r.press, 0.f);
  }
  double lo = 1e300, hi = -1e300;
  for (const mpi::ParticleRecord& r : copies) lo = std::min(lo, r.pos.x), hi = std::max(hi, r.pos.x);
  const double band_lo = lo + 0.3 * (hi - lo), band_hi = lo + 0.7 * (hi - lo);
  for (const auto& [a, b] : {std::pair{band_lo, band_hi}, std::pair{band_lo, band_lo}}) {
    std::vector<uint32_t> want_index;
    std::vector<double> want_x;
    for (size_t k = 0; k < owned.size(); ++k)
      if (!(a < copies[k].pos.x && copies[k].pos.x < b)) want_index.push_back(owned[k]), want_x.push_back(copies[k].pos.x);
    std::vector<uint32_t> index;
    std::vector<double> x;
    b_->owned_near_faces(0, a, b, index, x);
    EXPECT_EQ(index, want_index) << "band (" << a << ", " << b << ")";
    EXPECT_EQ(x, want_x) << "band (" << a << ", " << b << ")";
    if (a < b) {
      EXPECT_GT(index.size(), 0u);
      EXPECT_LT(index.size(), owned.size());
    } else {
      EXPECT_EQ(index.size(), owned.size());
    }
  }
}

TEST_P(HaloBackends, StatesTravelByIndex) {
  b_->build_neighbours();
  std::vector<uint32_t> ids;
  const std::vector<uint32_t> index = halo_indices(&ids);
  std::vector<HaloState> set(index.size());
  for (size_t k = 0; k < index.size(); ++k) {
    const size_t u = uploaded(ids[k]);
    set[k].pos = s_.p.pos[u] + Vec3d(0.1 * s_.bc.cd.constants.dp, 0, 0);
    set[k].vel = Vec3f(0.25f, 0.f, -float(k % 7));
    set[k].rho = 1000.f + float(k % 13);
  }
  b_->set_halo_states(index, set);
  std::vector<HaloState> got;
  b_->halo_states(index, got);
  ASSERT_EQ(got.size(), set.size());
  for (size_t k = 0; k < got.size(); ++k) {
    EXPECT_LE(norm(got[k].pos - set[k].pos), pos_tol());
    EXPECT_EQ(got[k].vel, set[k].vel);
    EXPECT_EQ(got[k].rho, set[k].rho);
    EXPECT_EQ(got[k].excl, kExclNone);
  }

  // Not in the health sums: a non-finite copy is not counted, the kinetic sum is the owned fluid's.
  std::vector<HaloState> nan_state = {got.front()};
  nan_state[0].rho = std::numeric_limits<float>::quiet_NaN();
  b_->set_halo_states({index.front()}, nan_state);
  const HealthSums h = b_->health_sums();
  double kinetic = 0;
  for (size_t k = 0; k < s_.owned; ++k)
    if (s_.p.type[k] == uint8_t(ParticleType::Fluid))
      kinetic += kinetic_per_mass<double>(s_.p.vel[k].x, s_.p.vel[k].y, s_.p.vel[k].z);
  EXPECT_EQ(h.nonfinite, 0u);
  EXPECT_NEAR(h.kinetic, kinetic, 1e-6 * kinetic);
  b_->set_halo_states({index.front()}, {got.front()});

  // A copy whose owner left: flagged, its last state kept; dropped at the next sort without being
  // reported or counted as flagged.
  HaloState gone;
  gone.excl = kExclOut;
  gone.gone = 1;
  b_->set_halo_states({index.back()}, {gone});
  std::vector<HaloState> last;
  b_->halo_states({index.back()}, last);
  EXPECT_EQ(last[0].excl, kExclOut);
  EXPECT_LE(norm(last[0].pos - set.back().pos), pos_tol());
  EXPECT_EQ(last[0].rho, set.back().rho);
  b_->build_neighbours();
  EXPECT_EQ(b_->interact().flagged, 0u);
  std::vector<ExcludedParticle> out;
  EXPECT_EQ(b_->collect_excluded(out), 0u);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(b_->size(), s_.owned);
  EXPECT_EQ(b_->current_ids().size(), s_.p.size() - 1);
}

// The interaction split around a halo refresh (HaloBackend::interact_interior, interact_rest;
// docs/DESIGN.md section 7.8): the interior part computes the owned particles farther than 2h
// from the cut, which no halo copy (x >= cut) can reach, with the copies' states stale; the refresh
// then writes new ones (densities 0.5 % up, velocities changed) and the rest part computes the
// others. Against the refresh written before one interact(), the reductions, the flagged count and
// the state after a predictor step (which reads every owned particle's acceleration and density
// rate) must be bitwise equal; the CPU splits (the interior's count brute-forced from the case,
// progress called meanwhile), the CUDA backend takes the default (nothing in the interior part).
// A band reaching the copies (hi = cut) must not be equal: the stale states then show.
TEST_P(HaloBackends, SplitInteractionIsTheWholePass) {
  const double support = 2.0 * double(float(s_.bc.cd.constants.h));
  std::vector<uint32_t> ids;
  b_->build_neighbours();
  const std::vector<uint32_t> index = halo_indices(&ids);
  std::vector<HaloState> refreshed;
  b_->halo_states(index, refreshed);
  for (size_t k = 0; k < refreshed.size(); ++k) {
    refreshed[k].rho *= 1.005f;
    refreshed[k].vel = refreshed[k].vel + Vec3f(0.f, 0.f, -0.05f * float(k % 5));
  }
  b_->set_halo_states(index, refreshed);
  const InteractionResult whole = b_->interact();
  b_->symplectic_predictor(kDt, nullptr, 0);
  ParticleArrays want;
  b_->download(want);

  const auto split = [&](double hi, size_t& computed, int& progress_calls) {
    std::unique_ptr<HaloBackend> b = make_halo_backend(GetParam());
    b->setup(backend_setup_for(s_.bc.cd, NeighbourListMode::Off));
    b->upload_with_halo(s_.p, s_.owned);
    b->build_neighbours();
    progress_calls = 0;
    computed = b->interact_interior({0, -std::numeric_limits<double>::infinity(), hi}, [&] { ++progress_calls; });
    std::vector<uint32_t> order;
    const std::vector<uint32_t> at = halo_indices(&order, b.get());
    EXPECT_EQ(order, ids);  // the same sort of the same particles: `refreshed` is in this order too
    b->set_halo_states(at, refreshed);
    const InteractionResult r = b->interact_rest();
    b->symplectic_predictor(kDt, nullptr, 0);
    ParticleArrays got;
    b->download(got);
    return std::pair{r, got};
  };
  size_t computed = 0;
  int progress_calls = 0;
  const auto [r, got] = split(s_.cut - support, computed, progress_calls);
  EXPECT_EQ(r.reductions.max_ace, whole.reductions.max_ace);
  EXPECT_EQ(r.reductions.max_vel, whole.reductions.max_vel);
  EXPECT_EQ(r.reductions.max_visc, whole.reductions.max_visc);
  EXPECT_EQ(r.flagged, whole.flagged);
  ASSERT_EQ(got.size(), want.size());
  ASSERT_EQ(got.id, want.id);
  EXPECT_EQ(got.pos, want.pos);
  EXPECT_EQ(got.vel, want.vel);
  EXPECT_EQ(got.rho, want.rho);

  size_t interior = 0;
  for (size_t k = 0; k < s_.owned; ++k) interior += s_.p.pos[k].x < s_.cut - support;
  ASSERT_GT(interior, 0u);
  ASSERT_LT(interior, s_.owned);
  EXPECT_EQ(computed, interior);
  // The CPU calls progress() between its blocks; the GPU while its interior kernel runs (none if it is done first).
  if (GetParam() == DeviceKind::Cpu) EXPECT_GT(progress_calls, 0);

  const auto [r_wide, got_wide] = split(s_.cut, computed, progress_calls);
  EXPECT_NE(got_wide.vel, want.vel) << "a band reaching the halo copies read no stale state";
}

INSTANTIATE_TEST_SUITE_P(Backends, HaloBackends, ::testing::Values(DeviceKind::Cpu, DeviceKind::Gpu),
                         [](const ::testing::TestParamInfo<DeviceKind>& i) {
                           return i.param == DeviceKind::Cpu ? std::string("Cpu") : std::string("Gpu");
                         });

}  // namespace
}  // namespace test
}  // namespace sph
