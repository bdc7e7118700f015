# GPU tests (label `gpu`): CPU and CUDA backends compared. They build without CUDA too and
# skip (GTEST_SKIP) where no GPU or no CUDA backend exists.
sph_add_test(test_gpu_backend SOURCES test_cpu_vs_gpu.cpp test_gpu_download.cpp test_gpu_probes.cpp LIBS sph_solver_testkit LABELS "gpu")
target_include_directories(test_gpu_backend PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The device neighbour walk, run on the host against the CPU cell list (needs the CUDA headers
# for double2, so only where the CUDA backend is built).
if(SPH_HAVE_CUDA)
  sph_add_test(test_gpu_neighbour_walk SOURCES test_neighbour_walk.cpp LIBS sph_solver CUDA::cudart_static
               LABELS "unit")
  # The interaction's warp walk on the device against the plain walk.
  sph_add_test(test_gpu_warp_walk SOURCES test_warp_walk.cu LIBS sph_solver CUDA::cudart LABELS "gpu")
  target_include_directories(test_gpu_warp_walk PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()
