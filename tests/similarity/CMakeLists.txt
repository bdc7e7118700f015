# Similarity (issue 28 item 5): the Poiseuille, Couette and still-water templates of data/ at
# 1 m, 0.1 m and 0.01 m with every dimensionless group kept, gencase and solve in-process (CPU),
# compared per particle. See README.md.
sph_add_test(test_similarity SOURCES test_similarity.cpp similarity.cpp scale_xml.cpp
             LIBS sph_solver_testkit sph_gencase LABELS "solver;case")
target_compile_definitions(test_similarity PRIVATE SPH_SIMILARITY_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
