# Benchmark tools (scripts/bench, scripts/bench_cpu): case builders that need no gencase (a GPU
# machine may lack CGAL and VTK), the host-side pair counts, and, with the CUDA backend, the
# memory probe and the card's ceilings. They build with or without the tests.
add_library(sph_bench STATIC tank_case.cpp neighbour_stats.cpp sorted_layout.cpp warp_stats.cpp cluster_stats.cpp
            lockstep_stats.cpp list_stats.cpp)
target_link_libraries(sph_bench PUBLIC sph_solver)
target_include_directories(sph_bench PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(make_dambreak_case make_dambreak_case.cpp)
target_link_libraries(make_dambreak_case PRIVATE sph_bench CLI11::CLI11)
add_executable(make_tank_case make_tank_case.cpp)
target_link_libraries(make_tank_case PRIVATE sph_bench CLI11::CLI11)

if(SPH_HAVE_CUDA AND TARGET sph_solver_cuda)
  add_executable(bench_memory bench_memory.cpp)
  target_link_libraries(bench_memory PRIVATE sph_solver CLI11::CLI11)
  add_executable(bench_ceilings bench_ceilings.cu)
  target_link_libraries(bench_ceilings PRIVATE CUDA::cudart_static)
endif()
