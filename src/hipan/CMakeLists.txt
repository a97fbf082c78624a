# one static library per layer; a layer links only the layers above it (docs: DESIGN.md)
add_library(hipan_core STATIC
  core/error.cc core/rng.cc core/config.cc core/files.cc core/progress.cc core/log.cc core/obs_layout.cc)
target_include_directories(hipan_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(hipan_core PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  spdlog::spdlog fmt::fmt TBB::tbb)

add_library(hipan_world STATIC
  world/world.cc world/world_io.cc world/maps.cc world/wfc.cc world/placement.cc
  world/family.cc world/tasks.cc world/terrain.cc)
target_link_libraries(hipan_world PUBLIC hipan_core)

add_library(hipan_robot STATIC robot/robot_shape.cc robot/robot_spec.cc robot/obs_layout.cc robot/kinematics.cc)
target_link_libraries(hipan_robot PUBLIC hipan_core)

add_library(hipan_plan STATIC
  plan/traversability.cc plan/gvd.cc plan/search.cc plan/path.cc plan/task_sampler.cc
  plan/planner.cc)
target_link_libraries(hipan_plan PUBLIC hipan_world hipan_robot)

add_library(hipan_sense STATIC
  sense/camera.cc sense/scene_mesh.cc sense/depth_renderer.cc sense/local_maps.cc sense/augment.cc
  sense/preprocess.cc sense/sense_config.cc sense/visit_counts.cc)
target_link_libraries(hipan_sense PUBLIC hipan_world hipan_robot)

# debian's mujoco cmake package names an include path (libqhull_r) that its -dev package
# does not bring, so the library is found directly
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
add_library(hipan_sim STATIC sim/scene.cc sim/hfield_contacts.cc sim/sim_batch.cc sim/scripted_gait.cc)
target_include_directories(hipan_sim PUBLIC ${MUJOCO_INCLUDE_DIR})
target_link_libraries(hipan_sim PUBLIC hipan_world hipan_robot ${MUJOCO_LIBRARY})

# learning: libtorch only here (and in policy-running files), behind a precompiled header

add_library(hipan_rl_io STATIC rl/safetensors.cc rl/policy_file.cc rl/blas_check.cc rl/metrics_log.cc)
target_link_libraries(hipan_rl_io PUBLIC hipan_core)
add_library(hipan_rl STATIC rl/modules.cc rl/gae.cc rl/ppo.cc rl/runner.cc rl/trainer.cc rl/dagger.cc rl/student.cc
            rl/nav_student.cc rl/trainer_registry.cc rl/distributed.cc rl/data_parallel.cc)
# training across processes (issue #47): libtorch's c10d ProcessGroupGloo, whose header needs
# gloo's (libgloo-dev); without them the build has the one-process path only
find_path(HIPAN_GLOO_INCLUDE gloo/config.h)
find_file(HIPAN_C10D_GLOO torch/csrc/distributed/c10d/ProcessGroupGloo.hpp PATHS ${TORCH_INCLUDE_DIRS})
if(HIPAN_GLOO_INCLUDE AND HIPAN_C10D_GLOO)
  set_source_files_properties(rl/distributed.cc PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO SKIP_PRECOMPILE_HEADERS ON)
  message(STATUS "hipan: distributed training with c10d/Gloo")
else()
  message(STATUS "hipan: no libgloo-dev: distributed training (WORLD_SIZE > 1) is not built, one process only")
endif()
target_link_libraries(hipan_rl PUBLIC hipan_rl_io ${TORCH_LIBRARIES})
target_precompile_headers(hipan_rl PRIVATE rl/torch_pch.h)

# what runs on a robot, torch-free: the low-level controller (below the tasks that train it and the
# tiers that run it) and the one writer of the high level's input
add_library(hipan_deploy STATIC deploy/low_level_controller.cc deploy/high_level_obs.cc deploy/safety.cc
            deploy/input_checks.cc deploy/robot_proprioception.cc deploy/runtime.cc)
target_link_libraries(hipan_deploy PUBLIC hipan_sim hipan_rl_io)

add_library(hipan_body STATIC body/response.cc body/body_model.cc)
target_link_libraries(hipan_body PUBLIC hipan_world hipan_robot hipan_plan)

# the dynamics tiers a high level drives: the body tier and the physics tier, below training and
# evaluation alike
add_library(hipan_tier STATIC tier/nav_tier.cc tier/body_tier.cc tier/physics_tier.cc tier/simulated_robot.cc)
target_link_libraries(hipan_tier PUBLIC hipan_body hipan_sim hipan_sense hipan_deploy)

add_library(hipan_tasks STATIC tasks/classic.cc tasks/registry.cc tasks/locomotion_rewards.cc
  tasks/command_curriculum.cc tasks/locomotion.cc tasks/locomotion_eval.cc tasks/locomotion_scenarios.cc
  tasks/navigation_rewards.cc
  tasks/path_curriculum.cc tasks/navigation.cc)
target_link_libraries(hipan_tasks PUBLIC hipan_core hipan_sim hipan_sense hipan_rl_io hipan_body hipan_deploy hipan_tier)

add_library(hipan_nav STATIC nav/navigator.cc nav/range_scan.cc nav/classical.cc nav/oracle.cc nav/hipan_teacher.cc
            nav/hipan_student.cc nav/runtime_navigator.cc)
target_link_libraries(hipan_nav PUBLIC hipan_body hipan_plan hipan_sense hipan_rl_io hipan_deploy)

# the benchmark harness: worlds, the job list, the parallel episodes and the record, on either tier
add_library(hipan_eval STATIC eval/evaluation.cc eval/benchmark.cc eval/diagnostics.cc)
target_link_libraries(hipan_eval PUBLIC hipan_nav hipan_tier)

add_library(hipan_viz STATIC viz/canvas.cc viz/world_render.cc viz/sense_render.cc viz/plot.cc viz/nav_figures.cc
            viz/replay.cc)
target_link_libraries(hipan_viz PUBLIC hipan_world hipan_plan hipan_sense hipan_eval PkgConfig::CAIRO)
