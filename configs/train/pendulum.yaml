# ppo on gymnasium's Pendulum-v1.
task: pendulum
num_envs: 32
iterations: 1300         # 1300 x 24 x 32 = 1.0M env steps
seed: 0
save_interval: 100
torch_threads: 1
ppo:
  steps_per_env: 24
  epochs: 5
  minibatches: 4
  clip: 0.2
  value_coef: 1.0
  gamma: 0.95            # pendulum baselines use a shorter horizon than 0.99
  lambda: 0.95
  entropy_coef: 0.0
  learning_rate: 1.0e-3
  schedule: adaptive
  desired_kl: 0.01
  max_grad_norm: 1.0
  network:
    actor_hidden: [64, 64]
    critic_hidden: [64, 64]
    init_std: 1.0
