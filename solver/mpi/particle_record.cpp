#include "solver/mpi/particle_record.h"

namespace sph::mpi {

RecordLayout layout_of(const ParticleArrays& p) {
  const size_t n = p.size();
  RecordLayout l;
  l.normal = n > 0 && p.normal.size() == n;
  l.press = n > 0 && p.press.size() == n;
  l.boundmode = n > 0 && p.boundmode.size() == n;
  l.verlet = n > 0 && p.vel_prev.size() == n && p.rho_prev.size() == n;
  return l;
}

ParticleRecord pack(const ParticleArrays& p, size_t i) {
  ParticleRecord r;
  r.pos = p.pos[i];
  r.vel = p.vel[i];
  r.rho = p.rho[i];
  r.id = p.id[i];
  r.mk = p.mk[i];
  r.type = p.type[i];
  if (i < p.normal.size()) r.normal = p.normal[i];
  if (i < p.press.size()) r.press = p.press[i];
  if (i < p.boundmode.size()) r.boundmode = p.boundmode[i];
  // Without Verlet's previous state (a fresh case), it starts equal to the current one, as
  // Backend::upload has it.
  r.vel_prev = i < p.vel_prev.size() ? p.vel_prev[i] : r.vel;
  r.rho_prev = i < p.rho_prev.size() ? p.rho_prev[i] : r.rho;
  return r;
}

void append(ParticleArrays& p, const ParticleRecord& r, const RecordLayout& l) {
  p.id.push_back(r.id);
  p.pos.push_back(r.pos);
  p.vel.push_back(r.vel);
  p.rho.push_back(r.rho);
  p.type.push_back(r.type);
  p.mk.push_back(r.mk);
  if (l.normal) p.normal.push_back(r.normal);
  if (l.press) p.press.push_back(r.press);
  if (l.boundmode) p.boundmode.push_back(r.boundmode);
  if (l.verlet) {
    p.vel_prev.push_back(r.vel_prev);
    p.rho_prev.push_back(r.rho_prev);
  }
}

ParticleArrays empty_arrays(const RecordLayout& l, size_t n) {
  ParticleArrays p;
  p.reserve(n);
  if (l.normal) p.normal.reserve(n);
  if (l.press) p.press.reserve(n);
  if (l.boundmode) p.boundmode.reserve(n);
  if (l.verlet) {
    p.vel_prev.reserve(n);
    p.rho_prev.reserve(n);
  }
  return p;
}

}  // namespace sph::mpi
