#pragma once
// The CPU backend: OpenMP loops over solver/physics/. Positions in double.
#include <vector>

#include "solver/backend.h"
#include "solver/cpu/cell_list.h"
#include "solver/halo_backend.h"
#include "solver/physics/integrate.h"
#include "solver/physics/pair_terms.h"

namespace sph {

class CpuBackend final : public HaloBackend {
 public:
  std::string name() const override { return "cpu"; }
  void setup(const BackendSetup& s) override;
  void upload(const ParticleArrays& p) override;
  void download(ParticleArrays& p) override;
  size_t size() const override { return id_.size() - halo_count_; }  // halo copies are not counted

  void build_neighbours() override;
  void boundary_correction(Stage stage, const MotionStep* motions, int motion_count) override;
  InteractionResult interact() override;
  std::vector<ProbeSample> probe(const std::vector<Vec3d>& points, double dry_threshold) override;
  void floating_loads(const Vec3d* centres, int count, FloatingLoad* out) override;  // cpu_floating.cpp

  void symplectic_predictor(double dt, const MotionStep* motions, int motion_count) override;
  void symplectic_corrector(double dt, const MotionStep* motions, int motion_count) override;
  void verlet_update(double dt, bool euler, const MotionStep* motions, int motion_count) override;

  uint64_t collect_excluded(std::vector<ExcludedParticle>& out) override;
  BackendTimings timings() const override { return timings_; }
  HealthSums health_sums() override;
  bool boundmode_counts(uint64_t (&counts)[kBoundModeCount]) const override;

  // For tests: the cell list of the last build_neighbours() and the particle arrays
  // (cell-sorted after build_neighbours(); active particles first). The time loop uses only the
  // Backend interface.
  const CellList& cells() const { return cells_; }
  const std::vector<uint8_t>& types() const { return type_; }
  const std::vector<Vec3d>& positions() const { return pos_; }
  const std::vector<Vec3f>& velocities() const { return vel_; }
  const std::vector<float>& densities() const { return rho_; }
  const std::vector<Vec3d>& positions_pre() const { return pos_pre_; }  // Symplectic: x^n
  const std::vector<float>& densities_pre() const { return rho_pre_; }  // Symplectic: rho^n; Verlet: rho^{n-1}
  const std::vector<Vec3f>& accelerations() const { return ace_; }      // dv/dt without gravity (fluid)
  const std::vector<float>& density_rates() const { return drho_; }     // drho/dt
  // mDBC (physics/walls.h; empty where the model keeps none): normal n_b, BoundMode byte,
  // tangential velocity t_b of the viscous term (new mDBC).
  const std::vector<Vec3f>& normals() const { return normal_; }
  const std::vector<uint8_t>& boundmodes() const { return boundmode_; }
  const std::vector<Vec3f>& tangential_velocities() const { return vel_visc_; }
  const std::vector<uint32_t>& ids() const { return id_; }

  // Several ranks (solver/halo_backend.h, docs/DESIGN.md section 7.8): particles
  // [owned_count, p.size()) are halo copies of other ranks' particles. They are neighbours in the
  // walks only: not integrated, downloaded, counted, checked or reported as excluded.
  void upload_with_halo(const ParticleArrays& p, size_t owned_count) override;
  bool is_halo(size_t i) const { return !halo_.empty() && halo_[i]; }
  const std::vector<uint32_t>& current_ids() override { return id_; }
  void halo_states(const std::vector<uint32_t>& index, std::vector<HaloState>& out) override;
  void set_halo_states(const std::vector<uint32_t>& index, const std::vector<HaloState>& states) override;
  double max_owned_displacement(int axis) override;
  bool exchanges_in_place() const override { return true; }
  void owned_near_faces(int axis, double lo, double hi, std::vector<uint32_t>& index, std::vector<double>& x) override;
  void copy_records(const std::vector<uint32_t>& index, std::vector<mpi::ParticleRecord>& out) override;
  void remove_and_append(const std::vector<uint32_t>& remove, const std::vector<mpi::ParticleRecord>& owned,
                         const std::vector<mpi::ParticleRecord>& halo) override;
  // refresh_neighbours_sorts(): the default (true): refresh_neighbours() builds the cell list again.
  // The split interaction (cpu_interaction.cpp).
  size_t interact_interior(const SlabInterior& band, const std::function<void()>& progress) override;
  InteractionResult interact_rest() override;

 private:
  // Which particles a pass of the interaction computes: every one (interact()), or the two parts
  // of an interaction split around a halo refresh (interact_interior, interact_rest).
  enum class InteractionPart { All, Interior, Rest };
  // computed: how many particles' pair sums the pass computed; progress (Interior only): called
  // between its blocks of particles.
  InteractionResult run_interaction(InteractionPart part, size_t& computed,
                                    const std::function<void()>* progress = nullptr);
  template <class O>
  InteractionResult interact_impl(InteractionPart part, size_t& computed, const std::function<void()>* progress);
  bool in_interior(size_t i) const;
  template <class O>
  void sps_pass();
  // The mDBC pass (cpu/cpu_mdbc.h) and the shifting pass (cpu/cpu_shifting.h), for one
  // dimension and kernel.
  friend void cpu_mdbc_pass(CpuBackend& b, Stage stage, const MotionStep* motions, int motion_count);
  friend void cpu_shifting_pass(CpuBackend& b, double dt);
  template <int D, KernelType K>
  void mdbc_pass(const MotionStep* motions, int motion_count);
  template <KernelType K>
  void shifting_pass(double dt);
  void permute(const std::vector<uint32_t>& order);
  // Appends p's particles as upload() sets them up (halo: as halo copies).
  void append_particles(const ParticleArrays& p, bool halo);
  // What download() gives, for particles index[k] only, in that order.
  void copy_particles(const std::vector<uint32_t>& index, ParticleArrays& p);
  void move_boundaries(const MotionStep* motions, int motion_count);
  int motion_slot(size_t i) const;
  int floating_body(size_t i) const;  // -1: not a floating body's particle
  bool bound_density_integrated(size_t i) const;
  void flag_fluid(size_t i);
  // A fluid particle's new state: position from + u.dx (wrapped), u's velocity and density, then its flags.
  void apply_fluid_update(size_t i, const Vec3d& from, const ParticleUpdate& u);
  // The update with the damping zones applied to its velocity at its new position.
  ParticleUpdate damped(ParticleUpdate u, const Vec3d& from, double dt) const;
  // fn(i, is_fluid) for every particle not flagged for exclusion, in parallel (the integrators' loop).
  template <class Fn>
  void for_each_kept_particle(Fn&& fn);

  // The particle arrays.
  std::vector<uint32_t> id_;
  std::vector<uint16_t> mk_;
  std::vector<uint8_t> type_;
  std::vector<Vec3d> pos_;
  std::vector<Vec3f> vel_;
  std::vector<float> rho_;
  std::vector<uint8_t> excl_;
  std::vector<uint8_t> halo_;    // several ranks: 1 for a halo copy (empty on one rank)
  size_t halo_count_ = 0;
  std::vector<Vec3d> pos_pre_;   // Symplectic: x^n
  std::vector<Vec3f> vel_pre_;   // Symplectic: v^n; Verlet: v^{n-1}
  std::vector<float> rho_pre_;   // Symplectic: rho^n; Verlet: rho^{n-1}
  std::vector<Vec3f> ace_;       // dv/dt without gravity (fluid)
  std::vector<float> drho_;
  std::vector<float> press_, tensile_;
  std::vector<Sym3f> tau_;       // SPS (3D laminar+SPS)
  std::vector<Vec3f> normal_;    // mDBC: n_b (empty for DBC)
  std::vector<uint8_t> boundmode_;  // mDBC: BoundMode codes (empty for DBC)
  std::vector<Vec3f> vel_visc_;  // new mDBC: t_b (empty otherwise)
  std::vector<FloatingLoad> floating_chunk_loads_;  // floating_loads(): per chunk and body (scratch)

  BackendSetup setup_;
  CellGrid grid_;
  CellList cells_;
  std::vector<uint8_t> cell_fluid_;
  std::vector<uint8_t> cell_near_fluid_;  // per cell: 1 where its stencil holds fluid (this sort)
  struct Scratch {  // reused by permute()
    std::vector<Vec3d> d;
    std::vector<Vec3f> f3;
    std::vector<float> f;
    std::vector<uint8_t> b;
    std::vector<uint16_t> h;
    std::vector<uint32_t> i;
    std::vector<Sym3f> s;
  } tmp_;
  int variant_ = -1;
  SlabInterior interior_;  // the band of the last interact_interior()
  InteractionResult interior_result_;  // its reductions, until interact_rest()
  bool interior_done_ = false;
  BackendTimings timings_;
};

}  // namespace sph
