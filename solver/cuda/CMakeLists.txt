# The CUDA backend (solver/cuda/): sph_solver_cuda, linked into sph_solver by
# solver/CMakeLists.txt when SPH_HAVE_CUDA. The CUDA runtime is linked statically so that
# `solve` and the tests run on a machine with only the driver.
add_library(sph_solver_cuda STATIC
  cuda_backend.cu
  cuda_backend_exchange.cu
  cuda_floating.cu
  cuda_halo.cu
  cuda_exchange.cu
  cuda_health.cu
  cuda_integrate.cu
  cuda_interaction.cu
  cuda_mdbc.cu
  cuda_neighbour_list.cu
  cuda_neighbours.cu
  cuda_probe.cu
  cuda_shifting.cu)
target_include_directories(sph_solver_cuda PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_solver_cuda PUBLIC sph_common CUDA::cudart_static)
target_compile_options(sph_solver_cuda PRIVATE
  $<$<COMPILE_LANGUAGE:CUDA>:--expt-relaxed-constexpr -lineinfo -Xcompiler=-Wall>)
# The pair loop's divisions and square roots as the hardware's fast approximations (a few ulp,
# denormals flushed): the interaction pass only; the mDBC sums and the integrator stay IEEE.
# Measured on the H100 (docs/PERFORMANCE.md, v3): the DBC step 41.4 -> 35.8 ms at 5.3 M particles,
# the CPU-vs-GPU tests within their tolerances.
option(SPH_CUDA_FAST_PAIR_MATH "Fast division/sqrt in the CUDA interaction kernel" ON)
if(SPH_CUDA_FAST_PAIR_MATH)
  set_source_files_properties(cuda_interaction.cu PROPERTIES COMPILE_OPTIONS "-prec-div=false;-prec-sqrt=false;-ftz=true")
endif()
