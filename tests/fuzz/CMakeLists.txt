# libFuzzer targets (configure with clang and -DSPH_BUILD_FUZZ=ON; scripts/fuzz does it). The
# whole build then carries -fsanitize=fuzzer-no-link,address,undefined (top-level CMakeLists).
foreach(target fuzz_case_xml fuzz_resolved_case fuzz_particle_file fuzz_point_list)
  add_executable(${target} ${target}.cpp)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_case_xml PRIVATE sph_gencase)
target_link_libraries(fuzz_resolved_case PRIVATE sph_common)
target_link_libraries(fuzz_particle_file PRIVATE sph_common)
target_link_libraries(fuzz_point_list PRIVATE sph_postproc)
