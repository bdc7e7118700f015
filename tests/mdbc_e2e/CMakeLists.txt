# mDBC end-to-end cases (issue 4): gencase -> solve (CPU) -> measurements against analytic
# references. e2e_cases.cpp holds the cases; test_mdbc_e2e asserts, mdbc_e2e_report prints
# (`scripts/validate --e2e` runs it for DBC / SlipMode 1 / the new mDBC and longer variants).
add_library(sph_mdbc_e2e STATIC e2e_cases.cpp)
target_link_libraries(sph_mdbc_e2e PUBLIC sph_solver_testkit)
target_include_directories(sph_mdbc_e2e PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(sph_mdbc_e2e PRIVATE
  SPH_GENCASE_EXE="$<TARGET_FILE:gencase>"
  SPH_MDBC_E2E_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(sph_mdbc_e2e gencase)

sph_add_test(test_mdbc_e2e SOURCES test_mdbc_e2e.cpp LIBS sph_mdbc_e2e LABELS "mdbc;case")

add_executable(mdbc_e2e_report mdbc_e2e_report.cpp)
target_link_libraries(mdbc_e2e_report PRIVATE sph_mdbc_e2e CLI11::CLI11)

sph_add_test(test_mdbc_pass SOURCES test_mdbc_pass.cpp LIBS sph_solver_testkit LABELS "mdbc;unit")
