# Each part of the tree keeps its tests in its own folder. Labels: `unit`, `case` (short
# simulations against a reference), `solver`, `mdbc`, `mpi` (mpirun runs), `gpu` (CPU and CUDA backends; they skip,
# GTEST_SKIP, where no GPU exists). `ctest -L case`, `ctest -LE gpu` pick by label.
function(sph_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_TESTS)
  # gtest_discover_tests writes a list-valued property unquoted into the discovered tests, so
  # only the first label would arrive: the labels are set after discovery, from the test list.
  if(T_LABELS)
    set(file "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels_include.cmake")
    file(WRITE "${file}"
         "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${T_LABELS}\")\nendif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${file}")
  endif()
endfunction()

add_subdirectory(common)
add_subdirectory(checks)  # python: scripts/checks' numerics
set(parts)
if(SPH_BUILD_GENCASE)
  list(APPEND parts gencase)
endif()
if(SPH_BUILD_SOLVER)
  list(APPEND parts solver mdbc gpu bench mpi)
  if(SPH_BUILD_GENCASE)
    list(APPEND parts mdbc_e2e similarity waves floating)  # gencase -> solve
  endif()
endif()
if(SPH_BUILD_POSTPROC)
  list(APPEND parts postproc)
endif()
foreach(part ${parts})
  add_subdirectory(${part})
endforeach()
