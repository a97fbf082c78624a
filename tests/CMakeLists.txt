find_package(GTest REQUIRED)
include(GoogleTest)

# one test binary per layer, mirroring src/hipan/
function(hipan_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES;LIBS" ${ARGN})
  if(NOT T_LABEL)
    set(T_LABEL fast)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE HIPAN_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # the idle workers of openmp and openblas asleep, as `hipan train` and `hipan bench` run them
  # (hipan/rl/blas_check.h)
  gtest_discover_tests(${name} PROPERTIES LABELS ${T_LABEL}
    ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE;OPENBLAS_THREAD_TIMEOUT=4" DISCOVERY_TIMEOUT 60)
endfunction()

hipan_test(test_core SOURCES core/rng_test.cc core/config_test.cc core/files_test.cc
  core/progress_test.cc LIBS hipan_core)
hipan_test(test_world SOURCES world/world_io_test.cc world/maps_test.cc world/wfc_test.cc
  world/family_test.cc world/terrain_test.cc LIBS hipan_world)
hipan_test(test_robot SOURCES robot/robot_shape_test.cc robot/robot_spec_test.cc LIBS hipan_robot)
hipan_test(test_plan SOURCES plan/search_test.cc plan/traversability_test.cc plan/planner_test.cc
  plan/path_test.cc LIBS hipan_plan)
hipan_test(test_sense SOURCES sense/depth_renderer_test.cc sense/local_maps_test.cc
  sense/augment_test.cc sense/preprocess_test.cc sense/visit_counts_test.cc LIBS hipan_sense hipan_bench_workloads)
hipan_test(test_sim SOURCES sim/sim_test.cc sim/hfield_contacts_test.cc LIBS hipan_sim)
hipan_test(test_tasks SOURCES tasks/locomotion_rewards_test.cc tasks/command_curriculum_test.cc
  tasks/locomotion_env_test.cc tasks/locomotion_eval_test.cc tasks/locomotion_scenarios_test.cc tasks/navigation_test.cc
  LIBS hipan_tasks)
hipan_test(test_metrics_log SOURCES rl/metrics_log_test.cc LIBS hipan_rl_io)
hipan_test(test_rl SOURCES rl/rl_test.cc rl/nav_student_test.cc LIBS hipan_rl hipan_tasks hipan_nav)
target_precompile_headers(test_rl REUSE_FROM hipan_rl)
hipan_test(test_distributed SOURCES rl/distributed_test.cc LIBS hipan_rl hipan_tasks)
target_precompile_headers(test_distributed REUSE_FROM hipan_rl)
hipan_test(test_learning SOURCES rl/learning_test.cc LIBS hipan_rl hipan_tasks hipan_world LABEL slow)
target_precompile_headers(test_learning REUSE_FROM hipan_rl)
hipan_test(test_task_worlds SOURCES plan/task_world_test.cc LIBS hipan_plan LABEL slow)
hipan_test(test_body SOURCES body/body_model_test.cc LIBS hipan_body)
hipan_test(test_nav SOURCES nav/nav_test.cc LIBS hipan_eval)
hipan_test(test_deploy SOURCES deploy/low_level_controller_test.cc deploy/safety_test.cc
  deploy/input_checks_test.cc deploy/robot_proprioception_test.cc deploy/runtime_test.cc LIBS hipan_deploy hipan_world)
hipan_test(test_tier SOURCES tier/physics_tier_test.cc LIBS hipan_eval hipan_tasks)
hipan_test(test_sim_to_sim SOURCES tier/sim_to_sim_test.cc LIBS hipan_eval)
hipan_test(test_eval SOURCES eval/one_path_test.cc eval/diagnostics_test.cc LIBS hipan_eval hipan_tasks)
# issue #23's soak: rss over millions of steps and ten thousand episodes, in one process
hipan_test(test_soak SOURCES eval/soak_test.cc LIBS hipan_eval hipan_viz LABEL slow)
hipan_test(test_viz SOURCES viz/world_render_test.cc viz/plot_test.cc viz/replay_test.cc LIBS hipan_viz)
# issue #23: the fuzz targets' corpora (seeds and earlier findings) replayed without libFuzzer
hipan_test(test_fuzz_replay SOURCES fuzz/fuzz_replay_test.cc fuzz/fuzz_input.cc fuzz/fuzz_world.cc fuzz/fuzz_tasks.cc
  fuzz/fuzz_config.cc fuzz/fuzz_response.cc fuzz/fuzz_policy.cc fuzz/fuzz_depth_frame.cc
  LIBS hipan_world hipan_plan hipan_body hipan_sense hipan_rl_io)
target_compile_definitions(test_fuzz_replay PRIVATE HIPAN_FUZZ_REPLAY)
hipan_test(test_cli SOURCES apps/cli_test.cc LIBS hipan_core)
add_dependencies(test_cli hipan)
# training across processes (issue #47), as processes: hipan launch, a killed rank; and to a target
hipan_test(test_launch SOURCES apps/launch_test.cc)
hipan_test(test_launch_learning SOURCES apps/launch_learning_test.cc LABEL slow)
foreach(t test_launch test_launch_learning)
  add_dependencies(${t} hipan)
  target_compile_definitions(${t} PRIVATE HIPAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()

# hipan view in a real browser (issue #22): headless chromium driven by playwright-core (node);
# exits 77, a skip, only when chromium cannot start
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
  add_test(NAME Viewer.ReplaysATaskInARealBrowser
           COMMAND ${NODE_EXECUTABLE} ${CMAKE_SOURCE_DIR}/tests/viewer/viewer_test.mjs $<TARGET_FILE:hipan>
                   ${CMAKE_BINARY_DIR}/test-output/viewer)
  set_tests_properties(Viewer.ReplaysATaskInARealBrowser PROPERTIES LABELS fast SKIP_RETURN_CODE 77 TIMEOUT 600)
else()
  message(WARNING "node not found: the viewer's browser test is not registered (scripts/setup installs it)")
endif()

# issue #43: the layering holds (DESIGN.md, "Layers"): no include from a lower layer to a higher one
add_test(NAME Layers.NoLowerLayerIncludesAHigherOne COMMAND ${CMAKE_SOURCE_DIR}/scripts/check-layers)
set_tests_properties(Layers.NoLowerLayerIncludesAHigherOne PROPERTIES LABELS fast)
# issue #48: the robot node and its simulated robot through ros 1 (a rosmaster on 127.0.0.1, in
# real time); built with them (apps/hipan_ros: c++17, as ros 1's message headers need)
# in real time: run alone (RUN_SERIAL), so that a parallel test does not starve the simulated robot
if(TARGET hipan_ros AND TARGET hipan_sim_serve)
  add_executable(test_ros apps/ros_test.cc)
  target_link_libraries(test_ros PRIVATE hipan_ros_bridge GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_ros PRIVATE HIPAN_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set_target_properties(test_ros PROPERTIES CXX_STANDARD 17)
  add_dependencies(test_ros hipan_ros hipan_sim_serve hipan)
  gtest_discover_tests(test_ros PROPERTIES LABELS slow RUN_SERIAL TRUE TIMEOUT 300 DISCOVERY_TIMEOUT 60)
endif()
