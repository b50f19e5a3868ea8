# The study's baseline: ../../params.yaml with study.yaml's `scale` keys.
# Written by studies/swimmer_on_snake/generate.py; do not edit. Variants set keys of it with
# `dvc exp run -S` (queue_variants.py), never by editing this file.
env:
  task: snake
  episode_length: 1000
  timestep: 0.01
  frame_skip: 5
  a1: 0.2
  a2: 0.2
  b1: 0.6
  r_max: 1.0
  time_feature: false
demonstrator:
  total_timesteps: 1500000
  n_steps_total: 2048
  clip_range: 0.2
  ent_coef: 0.0
  n_epochs: 10
  learning_rate: 0.0003
  batch_size: 64
  gamma: 0.99
  gae_lambda: 0.95
  schedule: linear
  n_envs: 8
  vec_env: threads
  update: numpy
  inference: numpy
  net_arch:
  - 64
  - 64
  log_std_init: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  clip_obs: 5.0
  seed: 0
  checkpoint_every: 5000
  curriculum:
    warmup_episodes: 100
    warmup_velocity: 0.1
    cycle:
    - 0.05
    - 0.1
    - 0.15
    - 0.2
    - 0.25
rollout:
  steps: 1000
  target_velocity: 0.1
  deterministic: false
  seed: 0
  workers: 2
noise_rollout:
  levels:
  - 0.0
  - 0.05
  - 0.1
  - 0.15
  - 0.2
  - 0.25
  - 0.3
  - 0.35
  - 0.4
  - 0.45
  - 0.5
  - 0.55
  - 0.6
  - 0.65
  - 0.7
  - 0.75
  - 0.8
  - 0.85
  - 0.9
  - 0.95
  episodes_per_level: 5
  seed: 0
data:
  n_train: 200
  n_test: 100
  n_sub: 100
  sub_len: 40
reward_net:
  approaches:
  - trex_pair
  seeds:
  - 0
  - 1
  - 2
  split_ratio: 0.8
  epochs: 80
  lr: 0.0001
  optimizer: adam
  batch_size: 64
  loss: bradley_terry
  keep: last
  matmul_precision: highest
  input_normalization: none
  weight_decay: 0.02
  inputs: observation
  masked_inputs: []
  demonstrations: checkpoints
  noise_margin: 0.3
extension_listwise:
  loss: plackett_luce
  approaches:
  - pair
  - triplet
  - naive_triplet
policy:
  total_timesteps: 1000000
  n_steps_total: 2048
  clip_range: 0.2
  ent_coef: 0.0
  n_epochs: 10
  learning_rate: 0.0003
  batch_size: 64
  gamma: 0.99
  gae_lambda: 0.95
  schedule: linear
  n_envs: 8
  vec_env: threads
  update: numpy
  inference: numpy
  net_arch:
  - 64
  - 64
  log_std_init: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  clip_obs: 5.0
  agents:
  - 0
  - 1
  - 2
  normalize_reward: true
  min_distance: 1.0
  reward_ensemble: mean
  ensemble_std_weight: 1.0
  reward_bound: none
  ctrl_cost: 0.1
  net_normalization: running_std
  net_clip: 10.0
  evaluation_seeds:
  - 0
  - 1
  - 2
  - 3
  - 4
  table_protocol: mean_action
controls:
  kinds:
  - untrained
  - ground_truth
  seed: 0
relabel:
  rounds: 0
  pairs_per_round: 100
  episodes_per_round: 2
  epochs: 1
  seed: 0
evaluation:
  random_permutations: 10000
  random_seed: 0
selection:
  confidence: 0.95
