# Calibration pipeline (docs/calibration.md): Hopper-v5, setting (a), T-REX's recipe
# (hiwonjoon/ICML2019-TREX, mujoco/, its README's default command). The same demonstrations as hopper_thesis.yaml: the sections env,
# demonstrator, rollout, controls and evaluation are the same in both files (tested), and
# the settings differ only in the pieces docs/calibration.md lists.
# Validated by the same code as ../../params.yaml (snake_trex.config).

env:
  task: Hopper-v5     # Gymnasium's task, its own reward and 1000-step time limit
  time_feature: false      # the thesis' PPO: no time feature in the policies' observation

demonstrator:              # the thesis' PPO (table A.1) on the task's true reward
  total_timesteps: 500000  # 100 checkpoints; the training ones (first 60, <= 300 k steps)
                           # stay far below PPO's level on the task (docs/calibration.md)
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
  net_arch: [64, 64]
  log_std_init: 0.0        # std 1.0: PPO1/PPO2's and SB3's default (the snake's -1 is the snake's)
  vf_coef: 0.5
  max_grad_norm: 0.5
  clip_obs: 5.0
  seed: 0
  checkpoint_every: 5000   # as the thesis (4.1)

rollout:
  steps: 1000              # one episode of the task's 1000 steps (Hopper: resets after a fall)
  deterministic: false     # sampled actions, as T-REX's --stochastic demonstrations
  seed: 0
  workers: 2

noise_rollout:             # D-REX's noise roll-outs (beyond the thesis; no stage here runs them)
  levels: [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45,
           0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95]  # D-REX's MuJoCo levels
  episodes_per_level: 5    # D-REX's MuJoCo roll-outs per level
  seed: 0

data:
  n_train: 60              # checkpoints 5 k .. 300 k train, 305 k .. 500 k test (extrapolation)
  n_test: 40
  n_sub: 334               # 60 x 334 sub-trajectories -> 10,020 pairs, T-REX's |D| = 10,000
  sub_len: 40              # T-REX's snippets of --max_steps 40

reward_net:                # T-REX's preference_learning.py
  approaches: [trex_pair]  # pairs from two trajectories, labelled by ground-truth return
  seeds: [0, 1, 2, 3, 4]   # --num_models 5, each on its own sample of pairs
  split_ratio: 0.8         # its 80 / 20 split
  epochs: 80               # 10,000 Adam steps of 64 pairs over 8,000 training pairs
  lr: 0.0001               # AdamOptimizer(1e-4)
  optimizer: adam
  batch_size: 64
  loss: bradley_terry      # softmax cross-entropy over the pair's returns
  keep: last               # no early stopping
  matmul_precision: highest
  input_normalization: none
  weight_decay: 0.02       # its loss adds 0.01 * Σ w², whose gradient is Adam's decay 0.02 * w
  inputs: observation      # T-REX's runs: --include_action off (its flag's default); r̂ of the observation
  masked_inputs: []        # the snake's input groups only (issue 20); the net sees every input
  demonstrations: checkpoints  # the checkpoints' demonstrations (D-REX's noise: beyond the thesis)
  noise_margin: 0.3        # D-REX's min_noise_margin (used by noise | mixed only)

policy:                    # table A.2 (as PPO2's MuJoCo defaults T-REX ran); T-REX's wrapper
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
  net_arch: [64, 64]
  log_std_init: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  clip_obs: 5.0
  agents: [0, 1, 2, 3, 4]  # --rl_runs 5
  normalize_reward: true   # baselines' VecNormalize on top of the wrapper (run.py)
  min_distance: 1.0
  reward_ensemble: mean    # all 5 nets for every agent
  ensemble_std_weight: 1.0
  reward_bound: none
  ctrl_cost: 0.1           # --ctrl_coeff 0.1
  net_normalization: running_std  # custom_reward preference_normalized
  net_clip: 10.0           # its cliprew
  evaluation_seeds: [0, 1, 2, 3, 4]
  table_protocol: mean_action

controls:
  kinds: [untrained, ground_truth]
  seed: 0

relabel:                   # issue 20 (h), beyond the thesis and T-REX: off in the calibration
  rounds: 0
  pairs_per_round: 100
  episodes_per_round: 2
  epochs: 1
  seed: 0

evaluation:
  random_permutations: 10000
  random_seed: 0
