#pragma once
// What the CUDA backend's neighbour lists (solver/cuda/neighbour_list.cuh) would hold for a case,
// counted on the host with the CPU cell list: per particle the candidates within 2h + skin that
// the interaction takes (fluid i: every j != i; boundary i: fluid j), which is what a list
// holds (tests/gpu/test_neighbour_list.cpp), and the pairs within 2h among them. The device
// stores 4 bytes an entry in rows of the longest list (entry k of every particle in row k),
// plus a 4-byte count: 4 (max + 1) bytes a particle.
#include <cstdint>
#include <ostream>

#include "common/case_description.h"
#include "common/particle_file.h"

namespace sph::bench {

struct ListStats {
  double skin = 0;  // fraction of 2h
  uint64_t particles = 0, entries = 0, pairs_2h = 0;
  uint32_t max_entries = 0;
};

ListStats count_list_entries(const CaseDescription& cd, const ParticleArrays& p, double skin);

// "list_<skin>_<field> value" lines: mean and max entries, the share within 2h, bytes a particle.
void write_list_stats(std::ostream& os, const ListStats& s);

}  // namespace sph::bench
