# The solver: physics headers (solver/physics/), the backend interface, the CPU backend, the
# time loop (solver/run/) as the library sph_solver, and the `solve` executable.
add_library(sph_solver STATIC
  backend.cpp
  cpu/cell_list.cpp
  cpu/cpu_backend.cpp
  cpu/cpu_floating.cpp
  cpu/cpu_interaction.cpp
  cpu/cpu_mdbc.cpp
  cpu/cpu_probe.cpp
  cpu/cpu_shifting.cpp
  mpi/particle_record.cpp
  mpi/slab_decomposition.cpp
  run/health_monitor.cpp
  run/health_report.cpp
  run/integrator.cpp
  run/awas_controller.cpp
  run/interrupt.cpp
  run/floating_driver.cpp
  run/floating_log.cpp
  run/motion_driver.cpp
  run/output.cpp
  run/output_schedule.cpp
  run/probe_log.cpp
  run/progress.cpp
  run/restart_check.cpp
  run/simulation.cpp
  run/snapshot_writer.cpp
  run/symplectic.cpp
  run/verlet.cpp)
target_include_directories(sph_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sph_solver PUBLIC sph_common OpenMP::OpenMP_CXX)
# -fno-math-errno: sqrtf becomes one instruction (errno is never read).
target_compile_options(sph_solver PRIVATE -Wall -Wextra -fno-math-errno)

# Several ranks (docs/DESIGN.md section 7.8): the exchanges through MPI, when the build has it.
if(SPH_HAVE_MPI)
  target_sources(sph_solver PRIVATE mpi/communicator.cpp mpi/distributed_backend.cpp)
  target_compile_definitions(sph_solver PUBLIC SPH_HAVE_MPI)
  target_link_libraries(sph_solver PUBLIC MPI::MPI_CXX)
endif()

# The CUDA backend (solver/cuda/, its own CMakeLists.txt) defines sph_solver_cuda with
# make_cuda_backend() and cuda_backend_device_present().
if(SPH_HAVE_CUDA AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cuda/CMakeLists.txt)
  add_subdirectory(cuda)
  target_compile_definitions(sph_solver PRIVATE SPH_HAVE_CUDA_BACKEND)
  target_link_libraries(sph_solver PUBLIC sph_solver_cuda)
endif()

add_executable(solve main.cpp)
target_link_libraries(solve PRIVATE sph_solver CLI11::CLI11)
