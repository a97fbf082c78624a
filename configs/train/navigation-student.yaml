# the high-level student pi_H^S (SPEC §5, paper Sec. IV-B; issue #21): dagger from the shipped
# teacher on its own roll-outs, on the body tier over the six training worlds. the student sees the
# depth image, o_p^H, x_m_hat and the final goal; a cnn + gru estimates z_s, a backbone copied from
# the teacher maps them to c. paper: 6 h, 128 robots on an rtx 4090; ours: <= 3 h on 2 cores.
task: navigation
algorithm: dagger
num_envs: 64             # paper: 128
iterations: 100000       # the wall cap below ends the run first
seed: 0
save_interval: 20
save_minutes: 10
torch_threads: 2          # 1 until 2026-12-23: openmp's spinning pool against the env's threads made the step 30x
                          # slower (docs/navigation-student.md); with its workers passive (main.cc) 2 gives +10 % samples/s
max_wall_hours: 2.0       # issue #44: the re-distillation from the teacher v3, <= 2 h (the v2f student: 3 h)
dagger:
  teacher: models/highlevel/teacher.safetensors
  steps_per_env: 32      # one chunk per iteration and the truncated-bptt length (3.2 s at 10 hz)
  beta_start: 1.0        # the teacher's command executed with probability beta_k = 0.9^k (ours)
  beta_decay: 0.9
  dataset_chunks: 24     # the aggregated dataset: the newest 24 chunks (49k steps)
  updates_per_iteration: 4   # gradient steps per iteration (ours)
  chunks_per_batch: 2        # chunks side by side in one step: 2 x 64 sequences of 32 steps
  learning_rate: 5.0e-4
  backbone_lr_scale: 0.1   # the backbone, a copy of the teacher's, learns 10x slower than the perception (ours)
  max_grad_norm: 1.0
  latent_weight: 1.0     # SPEC §5: ||c - c_hat||^2 + ||z_s - z_s_hat||^2, each term as the share of its
                         # label's variance left unexplained (the units of issue #19's low-level student)
  network:
    cnn: {channels: [16, 32, 32], kernels: [5, 3, 3], strides: [2, 2, 2], features: 64}   # ours
    memory: 64           # the gru's state (ours)
env:                     # the teacher's task (its config's env section) with what the student needs over it:
  base: navigation-teacher-v3-visits.yaml:env   # the teacher v3's (issue #44): its problem draw, its time limit,
                         # and its visits channel, which the env writes into the teacher's state for its labels
  curriculum:            # no sub-goals: the teacher labels the student's roll-outs from the final goal,
    enabled: false       # as in its evaluation (issue #21); a new problem every episode
    radius: 0.1          # m: the goal is reached
  student:               # the student's observation o = (o_D, o_p^H, x_m_hat, p_g^B) (SPEC §5)
    enabled: true
    depth: [45, 80]      # px: the policy's input, the 180 x 320 render (configs/sense.yaml) area-resized
                         # 4x for 2 cores (ours; the paper's cnn reads 180 x 320: docs/navigation-student.md)
    augment: true        # paper §IV-D: random erasing, blur, noise; the mount offset per episode
    # x_m_hat is the tier's: on the body tier x_m + the low-level student's measured estimator rmse,
    # from the response file's motion_estimate (models/lowlevel/response.yaml; SPEC Departures 7), the
    # same source evaluation reads
  physics:               # issue #21, the gap between the tiers: a share of the robots in mujoco with the
    share: 0.0           # low-level student in the loop (their x_m_hat the estimator's, no added noise);
    dr: none             # 0.25 of 16 robots made a dagger iteration's collect ~20 % slower (2026-12-21)
