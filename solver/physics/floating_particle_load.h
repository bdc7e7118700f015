#pragma once
// The load on one particle k of a floating body from its neighbours, gathered the same way by
// both backends (solver/cpu/cpu_floating.cpp, solver/cuda/cuda_floating.cu): each fluid
// neighbour j adds its pair term from j's side (fluid_pair with j as the self, physics/floating.h),
// each boundary neighbour of another rigid entity its contact force (physics/floating_contact.h);
// then the particle's force, contact force and their torques about the body's centre.
#include "common/hd.h"
#include "common/vec.h"
#include "solver/physics/floating.h"
#include "solver/physics/floating_contact.h"

namespace sph {

struct ParticleLoadGather {
  FluidAccum fluid;
  Vec3d contact{};

  // dr = x_k - x_j.
  template <class O>
  SPH_HD SPH_INLINE void fluid_neighbour(const PhysicsParams& p, const SelfData& self_j, const NeighbourData& nk,
                                         const Vec3f& dr, float r2) {
    fluid_pair<O>(p, self_j, nk, -dr, r2, fluid);
  }

  // body_j: the neighbour's body, -1 for a wall; body_mass: each body's particle mass. dr = x_k -
  // x_j, dv = v_k - v_j.
  SPH_HD SPH_INLINE void boundary_neighbour(const ContactParams& c, const double* body_mass, int body_k, int body_j,
                                            const Vec3d& dr, double r2, const Vec3d& dv) {
    if (!contact_partner(body_k, body_j)) return;
    contact += contact_pair_force(c, contact_pair_mass(body_mass[body_k], body_j >= 0 ? body_mass[body_j] : 0.0), dr,
                                  r2, dv);
  }

  // arm = x_k - the body's centre.
  SPH_HD FloatingLoad load(const PhysicsParams& p, const Vec3d& arm) const {
    FloatingLoad l;
    l.force = floating_particle_force(p, fluid);
    l.torque = cross(arm, l.force);
    l.contact_force = contact;
    l.contact_torque = cross(arm, contact);
    return l;
  }
};

}  // namespace sph
