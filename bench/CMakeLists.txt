# google benchmark binaries, one per layer; they share their workloads with `hipan bench`
add_executable(hipan_bench_world world_bench.cc)
target_link_libraries(hipan_bench_world PRIVATE hipan_bench_workloads benchmark::benchmark)
add_executable(hipan_bench_sense sense_bench.cc)
target_link_libraries(hipan_bench_sense PRIVATE hipan_bench_workloads benchmark::benchmark)
add_executable(hipan_bench_sim sim_bench.cc)
target_link_libraries(hipan_bench_sim PRIVATE hipan_bench_workloads benchmark::benchmark)
add_executable(hipan_bench_body body_bench.cc)
target_link_libraries(hipan_bench_body PRIVATE hipan_bench_workloads benchmark::benchmark)
