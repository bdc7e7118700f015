# Several MPI ranks (docs/DESIGN.md section 7.8). The slab decomposition needs no MPI; the runs
# (label mpi) start `mpirun --oversubscribe -np N solve` and are registered only with MPI.
sph_add_test(test_slab_decomposition SOURCES test_slab_decomposition.cpp LIBS sph_solver LABELS "solver;unit")

if(SPH_HAVE_MPI)
  # The runs' helpers (mpi_runs.h), shared by the CPU and the GPU runs.
  add_library(sph_mpi_runs STATIC mpi_runs.cpp)
  target_link_libraries(sph_mpi_runs PUBLIC sph_bench GTest::gtest)
  target_include_directories(sph_mpi_runs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(sph_mpi_runs PUBLIC SPH_SOLVE_EXE="$<TARGET_FILE:solve>"
                             SPH_MPIEXEC="${MPIEXEC_EXECUTABLE}" SPH_MPI_WORK="${CMAKE_CURRENT_BINARY_DIR}/work")
  # Open MPI refuses root without these (CI and this machine run as root); one OpenMP thread per
  # rank on the 2-core CI machine; no cross-memory attach (containers often forbid its ptrace). One
  # at a time (RUN_SERIAL): 4 oversubscribed ranks beside other tests would only slow each other.
  # Under scripts/sanitize: AddressSanitizer checks these runs too, but not for leaks, since Open MPI's
  # components keep what MPI_Init allocated past MPI_Finalize (LeakSanitizer reports it from
  # dlopened modules it cannot name, so no suppression can match); every other test checks leaks.
  # Set after discovery, as sph_add_test sets labels (a list).
  function(sph_add_mpi_runs target source labels)
    add_executable(${target} ${source})
    target_link_libraries(${target} PRIVATE sph_mpi_runs GTest::gtest_main)
    add_dependencies(${target} solve)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 TEST_LIST ${target}_TESTS)
    # Named as sph_add_test names its labels' file, so that scripts/gpu/pack_build finds the gpu ones.
    set(file "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels_include.cmake")
    file(WRITE "${file}" "if(${target}_TESTS)\n  set_tests_properties(\${${target}_TESTS} PROPERTIES LABELS \"${labels}\" "
                         "ENVIRONMENT \"OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMP_NUM_THREADS=1;"
                         "OMPI_MCA_btl_vader_single_copy_mechanism=none;ASAN_OPTIONS=detect_leaks=0\" RUN_SERIAL TRUE TIMEOUT 300)\n"
                         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${file}")
  endfunction()
  sph_add_mpi_runs(test_mpi_runs test_mpi_runs.cpp "mpi")
  # The in-place exchange against the full one, its counts, the ids over a long run.
  sph_add_mpi_runs(test_mpi_exchange test_mpi_exchange.cpp "mpi")
  # The halo refresh deferred into the interaction: bitwise the blocking one, which refreshes are deferred.
  sph_add_mpi_runs(test_mpi_overlap test_mpi_overlap.cpp "mpi")
  # The GPU backend on several ranks (2 ranks may share one card); skipped without a GPU.
  sph_add_mpi_runs(test_mpi_gpu_runs test_mpi_gpu_runs.cpp "mpi;gpu")
endif()
