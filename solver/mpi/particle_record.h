#pragma once
// One particle's state as the ranks exchange it (migration, halo, snapshot gather): every field
// of ParticleArrays in one trivially copyable record, sent as bytes.
#include <cstdint>
#include <vector>

#include "common/particle_file.h"

namespace sph::mpi {

struct ParticleRecord {
  Vec3d pos;
  Vec3f vel, normal, vel_prev;
  float rho = 0, press = 0, rho_prev = 0;
  uint32_t id = 0;
  uint16_t mk = 0;
  uint8_t type = 0, boundmode = 0;
};

// Which optional arrays a ParticleArrays carries (the same on every rank of a run).
struct RecordLayout {
  bool normal = false, press = false, boundmode = false, verlet = false;
};

RecordLayout layout_of(const ParticleArrays& p);
ParticleRecord pack(const ParticleArrays& p, size_t i);  // absent: zero (vel_prev, rho_prev: vel, rho)
// Appends r to p, filling the optional arrays `l` names.
void append(ParticleArrays& p, const ParticleRecord& r, const RecordLayout& l);
// An empty ParticleArrays with reserved room for n of layout l.
ParticleArrays empty_arrays(const RecordLayout& l, size_t n);

}  // namespace sph::mpi
