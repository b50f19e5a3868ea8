# Calibration pipeline (docs/calibration.md, "Swimmer"): Swimmer-v5 (issue 28), setting (a),
# T-REX's recipe (hiwonjoon/ICML2019-TREX, mujoco/, its README's default command). The same
# demonstrations as swimmer_thesis.yaml: the sections env, demonstrator, rollout, controls
# and evaluation are the same in both files (tested), and the settings differ only in the
# pieces docs/calibration.md lists.
#
# PPO (demonstrator, agents, controls) is not the thesis' here but a setting tuned for this
# task, rl-baselines3-zoo's ("zoo" below, DLR-RM/rl-baselines3-zoo): its published PPO agent
# sb3/ppo-Swimmer-v3, whose config sets env_wrapper sb3_contrib.common.wrappers.
# TimeFeatureWrapper, gamma 0.9999, n_timesteps 1e6, normalize {norm_obs: true, norm_reward:
# false} and policy MlpPolicy, every other value SB3's PPO default (the zoo's benchmark.md:
# ppo Swimmer-v3 281.6 +- 9.7 after 1 M steps). The zoo's later "tuned" Swimmer-v4 entry
# (hyperparams/ppo.yml at 208b6fd: gamma 0.9999, n_envs 4, n_steps 1024, batch_size 256,
# learning_rate 6e-4, gae_lambda 0.98) has no time feature; none of its values is mixed in,
# so that the setting is the v3 agent's as a whole. SB3's defaults that are no key here
# are ours too (snake_trex.rl.ppo, ppo_update): orthogonal initialisation, advantages
# normalised per minibatch, no value clipping, no target KL, no gSDE.
# Validated by the same code as ../../params.yaml (snake_trex.config).

env:
  task: Swimmer-v5         # Gymnasium's task, its own reward and 1000-step time limit
  time_feature: true       # zoo: env_wrapper TimeFeatureWrapper (sb3-contrib 2.9.2), 1 - t/1000
                           # appended for the policies only; the reward nets see the task's
                           # 8 observations, as T-REX's nets did (snake_trex.envs.tasks)

demonstrator:              # the zoo's PPO (as policy below) on the true reward, stopped early
  total_timesteps: 250000  # 100 checkpoints; the training ones (first 30, <= 75 k steps)
                           # meant to stay well below the 1 M-step ground-truth control (the
                           # zoo's agent: 282); the run must confirm it (docs/calibration.md)
  n_steps_total: 2048      # zoo: n_steps 2048 (SB3's default) x n_envs 1 per update
  clip_range: 0.2          # zoo: SB3's default clip_range 0.2, constant
  ent_coef: 0.0            # zoo: SB3's default
  n_epochs: 10             # zoo: SB3's default
  learning_rate: 0.0003    # zoo: SB3's default 3e-4, constant
  batch_size: 64           # zoo: SB3's default
  gamma: 0.9999            # zoo: gamma 0.9999, with the time feature (env.time_feature)
  gae_lambda: 0.95         # zoo: SB3's default
  schedule: constant       # zoo: plain numbers, no lin_ schedule, for learning rate and clip range
  n_envs: 1                # zoo: n_envs 1 (its default when an entry sets none)
  vec_env: dummy           # one environment: nothing to step in a second thread
  update: numpy            # our PPO update in numpy, SB3's maths (snake_trex.rl.ppo_update)
  inference: numpy         # the actor's forward pass in numpy, the same function (snake_trex.rl.actor)
  net_arch: [64, 64]       # zoo: MlpPolicy, SB3's pi and vf [64, 64] with tanh (snake_trex.rl.ppo)
  log_std_init: 0.0        # zoo: SB3's default initial std 1.0
  vf_coef: 0.5             # zoo: SB3's default
  max_grad_norm: 0.5       # zoo: SB3's default
  clip_obs: 10.0           # zoo: normalize {norm_obs: true}: VecNormalize's default clip_obs 10
  seed: 0
  checkpoint_every: 2500   # 100 checkpoints over 250 k steps (the other tasks: 100 over 500 k)

rollout:
  steps: 1000              # one episode of the task's 1000 steps
  deterministic: false     # sampled actions, as T-REX's --stochastic demonstrations
  seed: 0
  workers: 2

noise_rollout:             # D-REX's noise roll-outs (beyond the thesis; no stage here runs them)
  levels: [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45,
           0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95]  # D-REX's MuJoCo levels
  episodes_per_level: 5    # D-REX's MuJoCo roll-outs per level
  seed: 0

data:
  n_train: 30              # checkpoints 2.5 k .. 75 k train, 77.5 k .. 250 k test (extrapolation);
  n_test: 70               # 30, not 60: the declared remedy for a demonstrator that learned
                           # faster than expected (docs/calibration.md, "Swimmer")
  n_sub: 668               # 30 x 668 sub-trajectories -> 10,020 pairs, T-REX's |D| = 10,000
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

policy:                    # the zoo's PPO (above); T-REX's wrapper
  total_timesteps: 1000000 # zoo: n_timesteps 1e6 (and T-REX's agents: 1 M)
  n_steps_total: 2048      # zoo: n_steps 2048 (SB3's default) x n_envs 1 per update
  clip_range: 0.2          # zoo: SB3's default clip_range 0.2, constant
  ent_coef: 0.0            # zoo: SB3's default
  n_epochs: 10             # zoo: SB3's default
  learning_rate: 0.0003    # zoo: SB3's default 3e-4, constant
  batch_size: 64           # zoo: SB3's default
  gamma: 0.9999            # zoo: gamma 0.9999, with the time feature (env.time_feature)
  gae_lambda: 0.95         # zoo: SB3's default
  schedule: constant       # zoo: plain numbers, no lin_ schedule, for learning rate and clip range
  n_envs: 1                # zoo: n_envs 1 (its default when an entry sets none)
  vec_env: dummy           # one environment: nothing to step in a second thread
  update: numpy            # our PPO update in numpy, SB3's maths (snake_trex.rl.ppo_update)
  inference: numpy         # the actor's forward pass in numpy, the same function (snake_trex.rl.actor)
  net_arch: [64, 64]       # zoo: MlpPolicy, SB3's pi and vf [64, 64] with tanh (snake_trex.rl.ppo)
  log_std_init: 0.0        # zoo: SB3's default initial std 1.0
  vf_coef: 0.5             # zoo: SB3's default
  max_grad_norm: 0.5       # zoo: SB3's default
  clip_obs: 10.0           # zoo: normalize {norm_obs: true}: VecNormalize's default clip_obs 10
  agents: [0, 1, 2, 3, 4]  # --rl_runs 5
  normalize_reward: true   # T-REX: baselines' VecNormalize on top of the wrapper (run.py), for
                           # the agents and the controls; the zoo's norm_reward false is
                           # the demonstrator's (its VecNormalize has no reward
                           # normalisation); the ground-truth control stays the agents'
                           # PPO on the true reward, this key included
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
