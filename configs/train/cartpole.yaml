# ppo on cart-pole with a continuous force: rsl_rl's defaults except where noted.
task: cartpole
num_envs: 32
iterations: 300          # 300 x 24 x 32 = 230k env steps
seed: 0
save_interval: 50
torch_threads: 1
ppo:
  steps_per_env: 24      # rsl_rl num_steps_per_env
  epochs: 5
  minibatches: 4
  clip: 0.2
  clipped_value_loss: true
  value_coef: 1.0
  gamma: 0.99
  lambda: 0.95
  entropy_coef: 0.01
  learning_rate: 1.0e-3
  schedule: adaptive
  desired_kl: 0.01
  max_grad_norm: 1.0
  normalize_obs: true
  network:
    actor_hidden: [64, 64]   # a small task: small networks
    critic_hidden: [64, 64]
    init_std: 1.0
