# ppo on gymnasium's Pendulum-v1 (docs/TRAINING.md: run I of the tuning table).
task: pendulum
num_envs: 8
iterations: 976          # 976 x 128 x 8 = 1.0M env steps
seed: 0
save_interval: 100
torch_threads: 1
ppo:
  steps_per_env: 128     # longer rollouts than rsl_rl's 24 (pendulum baselines use 1024+)
  epochs: 10
  minibatches: 16
  clip: 0.2
  value_coef: 1.0
  gamma: 0.9             # pendulum baselines use a short horizon
  lambda: 0.9
  entropy_coef: 0.0
  learning_rate: 3.0e-4
  schedule: adaptive     # rsl_rl's kl-adaptive learning rate: fixed rates collapsed (docs/TRAINING.md)
  desired_kl: 0.01
  max_grad_norm: 1.0
  network:
    actor_hidden: [64, 64]
    critic_hidden: [64, 64]
    init_std: 0.5
