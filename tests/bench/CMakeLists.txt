sph_add_test(test_bench_stats SOURCES test_warp_stats.cpp test_cluster_stats.cpp test_lockstep_stats.cpp test_list_stats.cpp LIBS sph_bench
             LABELS "unit")
