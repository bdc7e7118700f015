// The CPU floating-body loads: per particle of a floating body, the reaction of its fluid
// neighbours (fluid_pair from j's side, physics/floating.h) and the contact of its boundary
// neighbours of other rigid entities (physics/floating_contact.h); summed per body into force and
// torque. Runs only for cases with floating bodies, after interact() (its pressures, tensile terms
// and SPS stresses), on the generic variant: the bodies' particles are few.
//
// The particles are cut into fixed chunks; each chunk sums its own body loads in particle order,
// in parallel, and the chunks' sums are added in chunk order: the result does not depend on the
// number of threads or their schedule (a restart continues bit for bit).
#include <omp.h>

#include <algorithm>

#include "common/error.h"
#include "solver/cpu/cpu_backend.h"
#include "solver/cpu/neighbour_source.h"
#include "solver/physics/floating_particle_load.h"

namespace sph {

namespace {

constexpr size_t kLoadChunk = 2048;

void add_load(FloatingLoad& sum, const FloatingLoad& l) {
  sum.force += l.force;
  sum.torque += l.torque;
  sum.contact_force += l.contact_force;
  sum.contact_torque += l.contact_torque;
}

}  // namespace

int CpuBackend::floating_body(size_t i) const {
  const uint16_t mk = mk_[i];
  return mk < setup_.floating_of_mk.size() ? setup_.floating_of_mk[mk] : -1;
}

void CpuBackend::floating_loads(const Vec3d* centres, int count, FloatingLoad* out) {
  const double t0 = omp_get_wtime();
  using O = GenericVariant;
  const PhysicsParams& p = setup_.physics;
  const ContactParams contact = floating_contact_params(p);
  const std::vector<double>& body_mass = setup_.floating_particle_mass;
  if (body_mass.size() < size_t(count))
    fail("floating loads: BackendSetup::floating_particle_mass holds ", body_mass.size(), " bodies, expected ", count);
  const bool cubic = p.kernel == KernelType::CubicSpline;
  const Vec3f* vel_visc = wall_has_tangential(p.bound) ? data_or_null(vel_visc_) : nullptr;
  const NeighbourSource<O> src{p,        type_.data(), vel_.data(), vel_visc, rho_.data(), press_.data(),
                               data_or_null(tensile_), data_or_null(tau_), data_or_null(boundmode_), cubic, p.sps};
  const size_t n = cells_.active_count();
  const double support2 = walk_support2<double>(p);
  const uint8_t fluid = uint8_t(ParticleType::Fluid);
  const size_t chunks = (n + kLoadChunk - 1) / kLoadChunk;
  floating_chunk_loads_.assign(chunks * size_t(count), FloatingLoad{});
#pragma omp parallel for schedule(dynamic, 1)
  for (size_t c = 0; c < chunks; ++c) {
    FloatingLoad* sums = floating_chunk_loads_.data() + c * size_t(count);
    const size_t end = std::min(n, (c + 1) * kLoadChunk);
    for (size_t k = c * kLoadChunk; k < end; ++k) {
      const int b = type_[k] == uint8_t(ParticleType::Moving) ? floating_body(k) : -1;
      if (b < 0 || b >= count) continue;
      const NeighbourData nk = src(uint32_t(k));
      const Vec3d vk(vel_[k]);
      ParticleLoadGather g;
      cells_.for_each_neighbour(pos_[k], pos_.data(), support2, [&](uint32_t j, const Vec3d& dr, double r2) {
        if (type_[j] == fluid)
          g.fluid_neighbour<O>(p, src.self(j), nk, Vec3f(dr), float(r2));
        else
          g.boundary_neighbour(contact, body_mass.data(), b,
                               type_[j] == uint8_t(ParticleType::Moving) ? floating_body(j) : -1, dr, r2,
                               vk - Vec3d(vel_[j]));
      });
      add_load(sums[b], g.load(p, pos_[k] - centres[b]));
    }
  }
  for (int b = 0; b < count; ++b) out[b] = FloatingLoad{};
  for (size_t c = 0; c < chunks; ++c)
    for (int b = 0; b < count; ++b) add_load(out[b], floating_chunk_loads_[c * size_t(count) + size_t(b)]);
  timings_.interaction += omp_get_wtime() - t0;
}

}  // namespace sph
