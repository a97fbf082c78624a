# ppo on gymnasium's Pendulum-v1 (docs/history/training-log.md: run D of the second tuning table). the
# published setting that solves it reliably (rl-baselines3-zoo's ppo: gamma 0.9, gae 0.95,
# lr 1e-3, 10 epochs of 64-128-sample mini-batches, no value clipping), with the learning rate
# annealed to 0 over the run in place of their state-dependent exploration: what a seed reaches
# is then held to the end instead of drifting, whatever the blas kernel's float noise.
task: pendulum
num_envs: 16
iterations: 244          # 244 x 256 x 16 = 1.0M env steps
seed: 0
save_interval: 100
torch_threads: 1
ppo:
  steps_per_env: 256     # 4096 samples per update (rl-zoo: 4 envs x 1024)
  epochs: 10
  minibatches: 32        # 128 samples each
  clip: 0.2
  clipped_value_loss: false  # sb3's default; a 0.2 clip on returns of -100 starves the critic
  value_coef: 0.5
  gamma: 0.9             # pendulum baselines use a short horizon
  lambda: 0.95
  entropy_coef: 0.0
  learning_rate: 1.0e-3
  schedule: linear       # annealed to 0 at the last iteration (cleanrl's anneal_lr)
  max_grad_norm: 0.5
  normalize_obs: false
  network:
    actor_hidden: [64, 64]
    critic_hidden: [64, 64]
    init_std: 0.5
