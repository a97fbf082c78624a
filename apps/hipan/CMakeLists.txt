# embree is the depth renderer's reference: only the benchmarks and the tests link it
find_package(embree 3 REQUIRED)
add_library(hipan_bench_workloads STATIC ${CMAKE_SOURCE_DIR}/bench/workloads.cc
  ${CMAKE_SOURCE_DIR}/bench/embree_scene.cc ${CMAKE_SOURCE_DIR}/bench/rl_workload.cc
  ${CMAKE_SOURCE_DIR}/bench/body_workload.cc ${CMAKE_SOURCE_DIR}/bench/navigation_workload.cc
  ${CMAKE_SOURCE_DIR}/bench/tier_workload.cc ${CMAKE_SOURCE_DIR}/bench/onboard_workload.cc
  ${CMAKE_SOURCE_DIR}/bench/distributed_workload.cc)
target_include_directories(hipan_bench_workloads PUBLIC ${CMAKE_SOURCE_DIR}/bench)
target_link_libraries(hipan_bench_workloads PUBLIC hipan_body hipan_plan hipan_world hipan_sense hipan_sim hipan_rl
  hipan_tasks hipan_eval embree)
target_precompile_headers(hipan_bench_workloads REUSE_FROM hipan_rl)

add_executable(hipan main.cc world_cmd.cc plan_cmd.cc sense_cmd.cc sim_cmd.cc train_cmd.cc bench_cmd.cc eval_cmd.cc figure_cmd.cc locomotion_cmd.cc launch_cmd.cc)
target_link_libraries(hipan PRIVATE hipan_eval hipan_nav hipan_rl hipan_tasks hipan_viz hipan_sim hipan_plan hipan_world hipan_bench_workloads CLI11::CLI11)
# train_cmd.cc runs policies: it shares the rl layer's precompiled torch header
target_precompile_headers(hipan REUSE_FROM hipan_rl)
