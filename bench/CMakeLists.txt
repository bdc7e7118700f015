# Benchmark tools for scripts/bench (issue 7). The case builder reuses the solver tests' tank
# builder (tests/solver), so it exists only where the tests are built; the memory probe and
# the ceilings need the CUDA backend.
if(NOT TARGET sph_solver_testkit)
  return()
endif()
add_library(sph_bench_stats STATIC neighbour_stats.cpp sorted_layout.cpp warp_stats.cpp cluster_stats.cpp lockstep_stats.cpp)
target_link_libraries(sph_bench_stats PUBLIC sph_solver)

add_executable(make_dambreak_case make_dambreak_case.cpp)
target_link_libraries(make_dambreak_case PRIVATE sph_bench_stats sph_solver_testkit CLI11::CLI11)

if(SPH_HAVE_CUDA AND TARGET sph_solver_cuda)
  add_executable(bench_memory bench_memory.cpp)
  target_link_libraries(bench_memory PRIVATE sph_solver CLI11::CLI11)
  add_executable(bench_ceilings bench_ceilings.cu)
  target_link_libraries(bench_ceilings PRIVATE CUDA::cudart_static)
endif()
