#include "solver/mpi/distributed_backend.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <type_traits>

#include "common/error.h"
#include "solver/halo_backend.h"
#include "solver/mpi/communicator.h"
#include "solver/mpi/particle_record.h"
#include "solver/mpi/slab_decomposition.h"
#include "solver/physics/walls.h"

namespace sph::mpi {

namespace {

constexpr uint32_t kNoIndex = ~uint32_t(0);
// Rebalance when the largest rank holds more than this above the mean.
constexpr double kImbalance = 1.10;

double now() { return MPI_Wtime(); }

// What the exchanges send as bytes.
static_assert(std::is_trivially_copyable_v<ExcludedParticle>);
static_assert(std::is_trivially_copyable_v<ParticleRecord>);
static_assert(std::is_trivially_copyable_v<HaloState>);

// Where a rank's exchange time goes (solve's summary line "exchange time", ExchangeStats).
enum class ExchangePhase { Exchange, IdMap, Refresh, Counts, Gathers, Count };

class DistributedBackend final : public Backend {
 public:
  DistributedBackend(std::vector<double> fixed_cuts, DeviceKind kind, bool announce, bool full_exchange, bool overlap,
                     bool keep_halo)
      : rank_(world_rank()), ranks_(world_size()), cuts_(std::move(fixed_cuts)), fixed_(!cuts_.empty()),
        overlap_(overlap), keep_halo_requested_(keep_halo) {
    if (fixed_ && int(cuts_.size()) != ranks_ - 1)
      fail("--slab-cuts: expected ", ranks_ - 1, " cuts for ", ranks_, " ranks, got ", cuts_.size());
    if (fixed_ && !std::is_sorted(cuts_.begin(), cuts_.end()))
      fail("--slab-cuts: expected increasing coordinates");
    gpu_ = kind == DeviceKind::Gpu;
    if (gpu_) {
      // Before the backend creates its stream: the device of this rank.
      const int local = node_local_rank();
      const std::string gpu = use_gpu_of_local_rank(local);
      if (announce)
        std::printf("solve: rank %d of %d (node-local rank %d): %s; CUDA-aware MPI: %s; the exchanges go through "
                    "host memory\n",
                    rank_, ranks_, local, gpu.c_str(), cuda_aware_mpi().c_str());
    }
    inner_ = make_halo_backend(kind);
    in_place_ = inner_->exchanges_in_place() && !full_exchange;
  }

  std::string name() const override { return inner_->name(); }

  void setup(const BackendSetup& s) override {
    const auto any_set = [](const std::vector<int>& v) {
      return std::any_of(v.begin(), v.end(), [](int k) { return k >= 0; });
    };
    const char* why = any_set(s.floating_of_mk)                    ? "floating bodies"
                      : any_set(s.motion_of_mk)                    ? "moving boundaries (motions)"
                      : s.physics.sps                              ? "the SPS turbulence model"
                      : s.physics.shifting.mode != ShiftMode::None ? "particle shifting (Shifting != 0)"
                                                                   : nullptr;
    if (why)
      fail("several MPI ranks (", ranks_, "): not supported yet: ", why, "; run on one rank (docs/DESIGN.md section 7.8)");
    setup_ = s;
    BackendSetup mine = s;
    // Every step's exchange reorders the particles (the lists' indices would be stale), so the
    // GPU's neighbour lists would be rebuilt at every step: their cost without their gain.
    if (gpu_ && s.neighbour_list == NeighbourListMode::On)
      fail("--neighbour-list on: not supported on several MPI ranks (", ranks_, "): every step's exchange reorders "
           "the particles; use auto or off (docs/DESIGN.md section 7.8)");
    mine.neighbour_list = NeighbourListMode::Off;
    inner_->setup(mine);
    // The Symplectic scheme's x^n (pos_pre) measures each step's displacement; Verlet exchanges every step.
    keep_halo_ = keep_halo_requested_ && in_place_ && s.algorithm == StepAlgorithm::Symplectic;
  }

  void upload(const ParticleArrays& p) override {
    const PhysicsParams& ph = setup_.physics;
    // What the backend's download carries between steps, as one rank's snapshot holds it.
    layout_ = layout_of(p);
    layout_.press = false;  // the backend computes it
    layout_.boundmode = wall_has_boundmode(ph.bound);
    layout_.verlet = setup_.algorithm == StepAlgorithm::Verlet;  // v^{n-1}, rho^{n-1}
    // Every rank reads the whole case: the slab axis, the halo width and the ids are the same on
    // each without communication.
    Vec3d lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    double ghost = 0;
    max_id_ = 0;
    for (size_t i = 0; i < p.size(); ++i) {
      max_id_ = std::max(max_id_, p.id[i]);
      if (p.type[i] == uint8_t(ParticleType::Fluid)) {
        lo = {std::min(lo.x, p.pos[i].x), std::min(lo.y, p.pos[i].y), std::min(lo.z, p.pos[i].z)};
        hi = {std::max(hi.x, p.pos[i].x), std::max(hi.y, p.pos[i].y), std::max(hi.z, p.pos[i].z)};
      } else if (layout_.normal && wall_has_boundmode(ph.bound)) {  // an mDBC model samples ghost nodes
        ghost = std::max(ghost, 2.0 * double(norm(p.normal[i])));  // |x_g - x_b| = 2 |n_b|
      }
    }
    axis_ = slab_axis(lo, hi, ph.dim, ph.periodic_x, ph.periodic_y);
    if (axis_ < 0)
      fail("several MPI ranks: the case is periodic along every axis the slabs could cut; run on one rank");
    // Across the seam a neighbour lies one increment away along the slab axis, where the halo,
    // chosen by the distance along that axis, does not look.
    if (ph.periodic_incs.axis >= 0 && axis_value(ph.periodic_incs.inc, axis_) != 0)
      fail("several MPI ranks: not supported yet: a periodic increment (", "XYZ"[ph.periodic_incs.axis],
           "PeriodicInc", "XYZ"[axis_], ") along the slab axis ", "xyz"[axis_], "; run on one rank");
    margin_ = keep_halo_ ? double(ph.h) : 0.5 * double(ph.h);
    halo_width_ = 2.0 * double(ph.h) + ghost + margin_;
    // A first share by index; the exchange sends each particle to its slab.
    ParticleArrays mine = empty_arrays(layout_, p.size() / size_t(ranks_) + 1);
    for (size_t i = size_t(rank_); i < p.size(); i += size_t(ranks_)) append(mine, pack(p, i), layout_);
    redistribute(mine, rebalance_due(mine.size(), true));
    map_ids();
  }

  void download(ParticleArrays& p) override {
    const Timed timed(*this, ExchangePhase::Gathers);
    ParticleArrays mine;
    inner_->download(mine);
    std::vector<ParticleRecord> recs(mine.size());
    for (size_t i = 0; i < mine.size(); ++i) recs[i] = pack(mine, i);
    const std::vector<ParticleRecord> all = gather(recs, false);
    RecordLayout l = layout_;
    l.press = true;
    p = empty_arrays(l, all.size());
    for (const ParticleRecord& r : all) append(p, r, l);
  }

  size_t size() const override { return global_count_; }

  void build_neighbours() override {
    // The last step's largest displacement along the slab axis (x^{n+1} - x^n, before anything
    // moves the particles), added to the bound of the drift since the last exchange.
    const double step = keep_halo_ ? global_owned_displacement() : 0;
    drift_ += step;
    // Flagged particles leave before the download (which drops them); they are reported with
    // the interaction's flagged count, as on one rank.
    inner_->collect_excluded(pending_);
    const uint64_t migrated = migrated_;
    if (in_place_ && !rebalance_due(inner_->size(), false)) {
      // The halo lists (from the last exchange, or the upload's) hold while no particle can have
      // drifted m/2 since; the coming step (its predictor moves about step / 2) is allowed twice
      // the last one's displacement.
      if (keep_halo_ && drift_ + 2 * step <= 0.5 * margin_) {
        map_ids();  // the collection may have moved particles (halo copies too)
        begin_refresh(false);  // the halo copies at their owners' x^{n+1} before the sort
        finish_refresh();
        ++stats_.kept;
      } else {
        exchange_in_place();
        ++stats_.incremental;
        drift_ = 0;
      }
    } else {
      ParticleArrays mine;
      {
        const Timed timed(*this, ExchangePhase::Exchange);
        in_backend([&] { inner_->download(mine); });
      }
      // In place, this branch is taken only because rebalancing is due.
      const bool rebalance = in_place_ || rebalance_due(mine.size(), false);
      stats_.rebalancing += rebalance;
      redistribute(mine, rebalance);
      ++stats_.full;
      drift_ = 0;
    }
    stats_.migrated += migrated_ - migrated;
    inner_->build_neighbours();
    map_ids();
  }

  ExchangeStats exchange_stats() override {
    ExchangeStats s = stats_;
    s.used = true;
    MPI_Allreduce(&stats_.migrated, &s.migrated, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    s.refreshes = refreshes_[0] + refreshes_[1];
    s.refreshes_before_interaction = refreshes_[1];
    s.deferred_refreshes = deferred_;
    double waits[3] = {refresh_wait_[0], refresh_wait_[1], reduction_wait_}, sums[3];
    MPI_Allreduce(waits, sums, 3, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    s.other_refresh_wait = sums[0] / ranks_;
    s.refresh_before_interaction_wait = sums[1] / ranks_;
    s.reduction_wait = sums[2] / ranks_;
    uint64_t interior[2] = {};
    MPI_Allreduce(interior_particles_, interior, 2, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    s.interior_share = interior[1] ? double(interior[0]) / double(interior[1]) : 0;
    constexpr int kPhases = int(ExchangePhase::Count);
    double mine[kPhases + 2], mean[kPhases + 2];
    std::copy(std::begin(phase_time_), std::end(phase_time_), mine);
    mine[kPhases] = exchange_backend_time_;
    mine[kPhases + 1] = exchange_all_to_all_time_;
    MPI_Allreduce(mine, mean, kPhases + 2, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    for (double& m : mean) m /= ranks_;
    s.exchange_seconds = mean[int(ExchangePhase::Exchange)];
    s.exchange_backend_seconds = mean[kPhases];
    s.exchange_all_to_all_seconds = mean[kPhases + 1];
    s.id_map_seconds = mean[int(ExchangePhase::IdMap)];
    s.refresh_seconds = mean[int(ExchangePhase::Refresh)];
    s.count_seconds = mean[int(ExchangePhase::Counts)];
    s.gather_seconds = mean[int(ExchangePhase::Gathers)];
    return s;
  }

  void refresh_neighbours() override {
    check_drift();
    // The CPU sorts again (it needs the halo's positions), the GPU keeps the predictor's cells.
    const bool sorts = inner_->refresh_neighbours_sorts();
    begin_refresh(!sorts);
    if (!overlap_ || sorts) finish_refresh();
    inner_->refresh_neighbours();
    if (sorts) map_ids();
  }

  void boundary_correction(Stage stage, const MotionStep* motions, int motion_count) override {
    if (!wall_corrects(setup_.physics.bound, stage)) return;  // a refresh in flight stays so (DBC: into interact())
    finish_refresh();  // the ghost nodes read the halo
    inner_->boundary_correction(stage, motions, motion_count);
    begin_refresh(true);  // corrected density, BoundMode, t_b
    if (!overlap_) finish_refresh();
  }

  InteractionResult interact() override {
    InteractionResult r;
    if (refresh_.pending()) {  // the interior particles first, while the halo travels
      interior_particles_[0] += inner_->interact_interior(interior_band(), progress_);
      interior_particles_[1] += inner_->size();
      finish_refresh();
      r = inner_->interact_rest();
      ++deferred_;
    } else {
      r = inner_->interact();
    }
    double mx[3] = {r.reductions.max_ace, r.reductions.max_vel, r.reductions.max_visc}, gmx[3];
    unsigned long long flagged = r.flagged + pending_.size(), gflagged = 0;
    const double t0 = now();  // where the ranks' imbalance in the interaction shows
    MPI_Allreduce(mx, gmx, 3, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    MPI_Allreduce(&flagged, &gflagged, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    reduction_wait_ += now() - t0;
    r.reductions = {gmx[0], gmx[1], gmx[2]};
    r.flagged = gflagged;
    return r;
  }

  std::vector<ProbeSample> probe(const std::vector<Vec3d>&, double) override {
    fail("several MPI ranks: probes (--probe) are not supported yet; run on one rank");
  }

  void symplectic_predictor(double dt, const MotionStep* m, int n) override { inner_->symplectic_predictor(dt, m, n); }
  void symplectic_corrector(double dt, const MotionStep* m, int n) override { inner_->symplectic_corrector(dt, m, n); }
  void verlet_update(double dt, bool euler, const MotionStep* m, int n) override {
    inner_->verlet_update(dt, euler, m, n);
  }

  uint64_t collect_excluded(std::vector<ExcludedParticle>& out) override {
    std::vector<ExcludedParticle> mine = std::move(pending_);
    pending_.clear();
    inner_->collect_excluded(mine);
    map_ids();
    const std::vector<ExcludedParticle> all = [&] {
      const Timed timed(*this, ExchangePhase::Gathers);
      return gather(mine, true);
    }();
    out.insert(out.end(), all.begin(), all.end());
    global_count_ -= all.size();
    return all.size();
  }

  BackendTimings timings() const override {
    BackendTimings t = inner_->timings();
    // The backend's own transfers within the timed phases (the halo's gathers and scatters, the
    // in-place exchange's copies) are inside those phases' times: counted once.
    t.transfer += -inner_transfer_in_phases_;
    for (double p : phase_time_) t.transfer += p;
    return t;
  }

  HealthSums health_sums() override {
    const HealthSums h = inner_->health_sums();
    HealthSums g;
    MPI_Allreduce(&h.nonfinite, &g.nonfinite, 1, MPI_UNSIGNED_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(&h.kinetic, &g.kinetic, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    return g;
  }

  bool boundmode_counts(uint64_t (&counts)[kBoundModeCount]) const override {
    // From the wall model, the same on every rank (a rank may hold no particle at all).
    if (!wall_has_boundmode(setup_.physics.bound)) return false;
    uint64_t mine[kBoundModeCount] = {};
    inner_->boundmode_counts(mine);
    MPI_Allreduce(mine, counts, kBoundModeCount, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    return true;
  }

 private:
  // Adds the wall time of its scope to phase_time_[phase] (scopes never nest), and the backend's
  // transfer seconds within it to inner_transfer_in_phases_.
  class Timed {
   public:
    Timed(DistributedBackend& b, ExchangePhase phase)
        : b_(b), phase_(phase), t0_(now()), inner0_(b.inner_->timings().transfer) {}
    ~Timed() {
      b_.phase_time_[int(phase_)] += now() - t0_;
      b_.inner_transfer_in_phases_ += b_.inner_->timings().transfer - inner0_;
    }
    Timed(const Timed&) = delete;
    Timed& operator=(const Timed&) = delete;

   private:
    DistributedBackend& b_;
    const ExchangePhase phase_;
    const double t0_, inner0_;
  };
  template <class Fn>
  void in_backend(Fn&& fn) {
    const double t0 = now();
    fn();
    exchange_backend_time_ += now() - t0;
  }
  template <class T>
  std::vector<std::vector<T>> timed_all_to_all(const std::vector<std::vector<T>>& send) {
    const double t0 = now();
    std::vector<std::vector<T>> got = all_to_all(send);
    exchange_all_to_all_time_ += now() - t0;
    return got;
  }

  // Sums this rank's `owned` count (with the exclusions pending) over the ranks into
  // global_count_; true where the cuts are to be computed anew (the first distribution, or the
  // largest rank above kImbalance times the mean), never with fixed cuts.
  bool rebalance_due(uint64_t owned, bool first) {
    const Timed timed(*this, ExchangePhase::Counts);
    uint64_t count = owned + pending_.size(), total = 0, largest = 0;
    MPI_Allreduce(&count, &total, 1, MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    MPI_Allreduce(&count, &largest, 1, MPI_UINT64_T, MPI_MAX, MPI_COMM_WORLD);
    global_count_ = total;
    return !fixed_ && (first || double(largest) > kImbalance * double(total) / double(ranks_));
  }

  // The full exchange: rebalancing (when due), migration of the owned particles `mine` to their
  // slabs, the halo, and the upload of owned + halo to this rank's backend.
  void redistribute(const ParticleArrays& mine, bool rebalance) {
    const Timed timed(*this, ExchangePhase::Exchange);
    if (rebalance) this->rebalance(mine);

    // Migration: each particle to the rank of its slab.
    std::vector<std::vector<ParticleRecord>> send(static_cast<size_t>(ranks_));
    for (size_t i = 0; i < mine.size(); ++i) send[size_t(slab_of(cuts_, axis_value(mine.pos[i], axis_)))].push_back(pack(mine, i));
    migrated_ += mine.size() - send[size_t(rank_)].size();
    std::vector<std::vector<ParticleRecord>> got = timed_all_to_all(send);
    std::vector<ParticleRecord> owned;
    for (auto& g : got) owned.insert(owned.end(), g.begin(), g.end());

    // Halo: each owned particle within halo_width_ of another rank's slab, to that rank.
    for (auto& s : send) s.clear();
    send_ids_.assign(size_t(ranks_), {});
    for (const ParticleRecord& r : owned)
      for_each_halo_rank(r.pos, [&](int q) {
        send[size_t(q)].push_back(r);
        send_ids_[size_t(q)].push_back(r.id);
      });
    got = timed_all_to_all(send);
    ParticleArrays local = empty_arrays(layout_, owned.size());
    for (const ParticleRecord& r : owned) append(local, r, layout_);
    const size_t owned_count = local.size();
    append_halo(got, local);
    in_backend([&] { inner_->upload_with_halo(local, owned_count); });
  }

  // The in-place exchange (HaloBackend::exchanges_in_place): only the migrants and the halo
  // travel; the particles that stay keep their place in the backend's arrays.
  void exchange_in_place() {
    const Timed timed(*this, ExchangePhase::Exchange);
    // Only a particle within halo_width_ of this slab's faces (or beyond them) can leave it or be
    // a halo copy of another rank; the band it skips is a little narrower than that (rounding).
    const double inf = std::numeric_limits<double>::infinity(), reach = 1.001 * halo_width_;
    const double lo = rank_ > 0 ? cuts_[size_t(rank_ - 1)] : -inf, hi = rank_ < ranks_ - 1 ? cuts_[size_t(rank_)] : inf;
    in_backend([&] { inner_->owned_near_faces(axis_, lo + reach, hi - reach, index_, coord_); });
    // Migration: the owned particles outside this slab, to the rank of their slab.
    std::vector<std::vector<uint32_t>> leave(static_cast<size_t>(ranks_)), halo(static_cast<size_t>(ranks_));
    std::vector<uint32_t> removed;
    for (size_t k = 0; k < index_.size(); ++k) {
      const int q = slab_of(cuts_, coord_[k]);
      if (q == rank_) {
        for_each_halo_rank_of(coord_[k], [&](int to) { halo[size_t(to)].push_back(index_[k]); });
      } else {
        leave[size_t(q)].push_back(index_[k]);
        removed.push_back(index_[k]);
      }
    }
    migrated_ += removed.size();
    std::vector<std::vector<ParticleRecord>> send(static_cast<size_t>(ranks_));
    records_by_rank(leave, send);
    const std::vector<std::vector<ParticleRecord>> arrived = timed_all_to_all(send);

    // Halo: the particles that stayed and those that arrived, within halo_width_ of another slab.
    records_by_rank(halo, send);
    send_ids_.assign(size_t(ranks_), {});
    for (int q = 0; q < ranks_; ++q)
      for (const ParticleRecord& r : send[size_t(q)]) send_ids_[size_t(q)].push_back(r.id);
    std::vector<ParticleRecord> owned;
    for (const auto& from : arrived)
      for (const ParticleRecord& r : from) {
        owned.push_back(r);
        for_each_halo_rank(r.pos, [&](int q) {
          send[size_t(q)].push_back(r);
          send_ids_[size_t(q)].push_back(r.id);
        });
      }
    const std::vector<std::vector<ParticleRecord>> got = timed_all_to_all(send);
    std::vector<ParticleRecord> copies;
    recv_ids_.assign(size_t(ranks_), {});
    for (int q = 0; q < ranks_; ++q)
      for (const ParticleRecord& r : got[size_t(q)]) {
        copies.push_back(r);
        recv_ids_[size_t(q)].push_back(r.id);
      }
    in_backend([&] { inner_->remove_and_append(removed, owned, copies); });
  }

  // fn(q) for every rank q other than this one whose slab lies within halo_width_ of coordinate x.
  template <class Fn>
  void for_each_halo_rank_of(double x, Fn&& fn) const {
    const int lo = slab_of(cuts_, x - halo_width_), hi = slab_of(cuts_, x + halo_width_);
    for (int q = lo; q <= hi; ++q)
      if (q != rank_) fn(q);
  }
  template <class Fn>
  void for_each_halo_rank(const Vec3d& pos, Fn&& fn) const {
    for_each_halo_rank_of(axis_value(pos, axis_), fn);
  }

  // out[q]: the records of the backend's particles lists[q], in that order (one backend call).
  void records_by_rank(const std::vector<std::vector<uint32_t>>& lists, std::vector<std::vector<ParticleRecord>>& out) {
    index_.clear();
    for (const auto& l : lists) index_.insert(index_.end(), l.begin(), l.end());
    if (!index_.empty()) in_backend([&] { inner_->copy_records(index_, records_); });
    size_t at = 0;
    for (size_t q = 0; q < lists.size(); ++q) {
      out[q].assign(records_.begin() + std::ptrdiff_t(at), records_.begin() + std::ptrdiff_t(at + lists[q].size()));
      at += lists[q].size();
    }
  }

  // Appends the halo copies each rank sent (got[q]) to `p` and records their ids (recv_ids_).
  void append_halo(const std::vector<std::vector<ParticleRecord>>& got, ParticleArrays& p) {
    recv_ids_.assign(size_t(ranks_), {});
    for (int q = 0; q < ranks_; ++q)
      for (const ParticleRecord& r : got[size_t(q)]) {
        append(p, r, layout_);
        recv_ids_[size_t(q)].push_back(r.id);
      }
  }

  // New cuts at the particle-count quantiles of every rank's particles now.
  void rebalance(const ParticleArrays& mine) {
    double lohi[2] = {1e300, 1e300};  // min x, -max x
    for (const Vec3d& x : mine.pos) {
      const double v = axis_value(x, axis_);
      lohi[0] = std::min(lohi[0], v);
      lohi[1] = std::min(lohi[1], -v);
    }
    double g[2];
    MPI_Allreduce(lohi, g, 2, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    if (!(g[0] <= -g[1])) return;  // no particles anywhere
    const double bin = 0.25 * double(setup_.physics.dp);
    SlabHistogram h(g[0], -g[1], bin);
    for (const Vec3d& x : mine.pos) h.add(axis_value(x, axis_));
    std::vector<uint64_t> sum(h.counts.size());
    MPI_Allreduce(h.counts.data(), sum.data(), int(sum.size()), MPI_UINT64_T, MPI_SUM, MPI_COMM_WORLD);
    h.counts = std::move(sum);
    cuts_ = slab_cuts(h, ranks_);
  }

  // index_of_id_[id]: where particle `id` lies in the backend's arrays now. Rebuilt whole: writing
  // back only the entries of the ids held before was slower up to 8 ranks (measured, solver/README.md).
  void map_ids() {
    const Timed timed(*this, ExchangePhase::IdMap);
    index_of_id_.assign(size_t(max_id_) + 1, kNoIndex);
    const std::vector<uint32_t>& ids = inner_->current_ids();
    for (size_t i = 0; i < ids.size(); ++i) index_of_id_[ids[i]] = uint32_t(i);
    plan_refresh();
  }

  // The halo refresh's indices in the backend's order, from the step's halo lists and the id map:
  // the states sent (the particles still held), whether some were collected since the exchange,
  // the copies that take the states received, and whether every one of them is still held. With
  // nothing collected the refresh reads into and writes from MPI's buffers whole. A collection comes
  // between where the halo lists are kept over steps (build_neighbours collects, then refreshes):
  // an owner gone sends a gone state, a copy gone takes nothing (tests/mpi: ExclusionsCountedOverRanks).
  void plan_refresh() {
    refresh_send_counts_.assign(size_t(ranks_), 0);
    refresh_recv_counts_.assign(size_t(ranks_), 0);
    refresh_send_index_.clear();
    refresh_recv_index_.clear();
    for (int q = 0; q < ranks_; ++q) {
      refresh_send_counts_[size_t(q)] = send_ids_[size_t(q)].size();
      refresh_recv_counts_[size_t(q)] = recv_ids_[size_t(q)].size();
      for (uint32_t id : send_ids_[size_t(q)])
        if (index_of_id_[id] != kNoIndex) refresh_send_index_.push_back(index_of_id_[id]);
      for (uint32_t id : recv_ids_[size_t(q)]) refresh_recv_index_.push_back(index_of_id_[id]);
    }
    size_t sent = 0;
    for (size_t c : refresh_send_counts_) sent += c;
    refresh_sends_all_ = refresh_send_index_.size() == sent;
    refresh_receives_all_ =
        std::find(refresh_recv_index_.begin(), refresh_recv_index_.end(), kNoIndex) == refresh_recv_index_.end();
  }

  // The halo refresh (same lists as the step's halo exchange, so the counts are known): the halo
  // copies take their owners' state. begin_refresh() makes one bulk read of every state sent and
  // posts the exchange; finish_refresh() waits for it and makes one bulk write of every state
  // received, at the indices plan_refresh() found at the last id map (every sort is followed by one).
  // before_interaction: no pass but the interaction reads the halo before it (so it may be deferred).
  void begin_refresh(bool before_interaction) {
    const Timed timed(*this, ExchangePhase::Refresh);
    refresh_.set_counts(refresh_send_counts_, refresh_recv_counts_);
    std::vector<HaloState>& send = refresh_.send_buffer();
    if (refresh_sends_all_) {
      inner_->halo_states(refresh_send_index_, send);
    } else {
      inner_->halo_states(refresh_send_index_, states_);
      size_t at = 0, k = 0;
      for (int q = 0; q < ranks_; ++q)
        for (uint32_t id : send_ids_[size_t(q)]) {
          HaloState& s = send[k++];
          if (index_of_id_[id] != kNoIndex) {
            s = states_[at++];
          } else {  // collected since the exchange: gone for the neighbours too
            s = HaloState{};
            s.excl = kExclOut;
            s.gone = 1;
          }
        }
    }
    refresh_.start();
    refresh_before_interaction_ = before_interaction;
    ++refreshes_[before_interaction];
  }

  void finish_refresh() {
    if (!refresh_.pending()) return;
    const Timed timed(*this, ExchangePhase::Refresh);
    const std::vector<HaloState>& got = refresh_.finish(refresh_wait_[refresh_before_interaction_]);
    if (refresh_receives_all_) {  // got lies in the order of refresh_recv_index_ (rank after rank)
      inner_->set_halo_states(refresh_recv_index_, got);
      return;
    }
    index_.clear();
    states_.clear();
    for (size_t k = 0; k < refresh_recv_index_.size(); ++k)
      if (refresh_recv_index_[k] != kNoIndex) {
        index_.push_back(refresh_recv_index_[k]);
        states_.push_back(got[k]);
      }
    inner_->set_halo_states(index_, states_);
  }

  // The owned particles that no halo copy can reach (HaloBackend::interact_interior). A halo copy
  // lay outside this slab [lo, hi) at the last exchange and has moved at most m/2 along the slab
  // axis since (check_drift), so within the slab less 2h + m/2 from each face no owned particle has
  // a halo copy closer than 2h, the kernel's support, along the axis (a periodic increment along
  // the slab axis, which would shift the walk's query across the seam, is refused in upload()).
  SlabInterior interior_band() const {
    const double reach = 2.0 * double(setup_.physics.h) + 0.5 * margin_;
    const double inf = std::numeric_limits<double>::infinity();
    const double lo = rank_ > 0 ? cuts_[size_t(rank_ - 1)] : -inf, hi = rank_ < ranks_ - 1 ? cuts_[size_t(rank_)] : inf;
    return {axis_, lo + reach, hi - reach};
  }

  // The halo lists hold up to the corrector's interaction (x^{n+1/2}): no owned particle may have
  // moved along the slab axis (never periodic) more than half the halo's margin since the last
  // exchange (drift_ up to x^n, plus the predictor's half step).
  void check_drift() {
    const double g = global_owned_displacement();
    if (drift_ + g > 0.5 * margin_)
      fail("several MPI ranks: the particles may have moved ", drift_ + g, " m along the slab axis since the last "
           "exchange (", g, " m in this half step), more than the halo's margin allows (", 0.5 * margin_,
           " m); the time step is too large for this case (CFL)");
  }
  // The largest |x_axis - x^n_axis| of the owned particles over every rank.
  double global_owned_displacement() {
    const Timed timed(*this, ExchangePhase::Counts);
    double d = inner_->max_owned_displacement(axis_);
    double g = 0;
    MPI_Allreduce(&d, &g, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    return g;
  }

  const int rank_, ranks_;
  std::unique_ptr<HaloBackend> inner_;
  BackendSetup setup_;
  RecordLayout layout_;
  std::vector<double> cuts_;
  const bool fixed_;
  bool gpu_ = false;
  int axis_ = 0;
  double halo_width_ = 0, margin_ = 0;
  uint32_t max_id_ = 0;
  uint64_t global_count_ = 0;
  std::vector<ExcludedParticle> pending_;
  std::vector<std::vector<uint32_t>> send_ids_, recv_ids_;
  std::vector<uint32_t> index_of_id_;
  // plan_refresh()'s lists, valid until the next map_ids().
  std::vector<size_t> refresh_send_counts_, refresh_recv_counts_;
  std::vector<uint32_t> refresh_send_index_, refresh_recv_index_;
  bool refresh_sends_all_ = true, refresh_receives_all_ = true;
  std::vector<uint32_t> index_;   // scratch of the refresh and of exchange_in_place
  std::vector<HaloState> states_;
  std::vector<double> coord_;     // exchange_in_place's scratch
  std::vector<ParticleRecord> records_;  // records_by_rank's scratch
  bool in_place_ = false;
  uint64_t migrated_ = 0;
  ExchangeStats stats_;
  // The wall time of each ExchangePhase on this rank, and within ExchangePhase::Exchange the
  // backend's calls and the all-to-alls; the backend's transfer seconds inside the phases.
  double phase_time_[int(ExchangePhase::Count)] = {};
  double exchange_backend_time_ = 0, exchange_all_to_all_time_ = 0, inner_transfer_in_phases_ = 0;
  const bool overlap_;  // the refreshes before an interaction overlap it (solve --mpi-no-overlap: not)
  // The halo lists kept over steps (solve --mpi-exchange-every-step: not): asked, and where it applies
  // (in place, Symplectic); drift_: the bound on any owned particle's displacement along the slab
  // axis since the last exchange (a sum of each step's largest).
  const bool keep_halo_requested_;
  bool keep_halo_ = false;
  double drift_ = 0;
  KnownCountsAllToAll<HaloState> refresh_;
  const std::function<void()> progress_ = [this] { refresh_.progress(); };
  // [1]: the refreshes before an interaction (begin_refresh), [0]: the others; deferred_: into interact().
  uint64_t refreshes_[2] = {}, deferred_ = 0;
  bool refresh_before_interaction_ = false;  // of the refresh in flight
  uint64_t interior_particles_[2] = {};  // over the split interactions: computed in the interior, owned
  double refresh_wait_[2] = {};  // this rank's seconds in the refreshes' MPI_Wait, as refreshes_
  double reduction_wait_ = 0;    // and in interact()'s reductions
};

}  // namespace

std::unique_ptr<Backend> make_distributed_backend(std::vector<double> fixed_cuts, DeviceKind kind, bool announce,
                                                  bool full_exchange, bool overlap, bool keep_halo) {
  return std::make_unique<DistributedBackend>(std::move(fixed_cuts), kind, announce, full_exchange, overlap,
                                              keep_halo);
}

}  // namespace sph::mpi
