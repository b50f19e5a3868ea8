# Paper-scale parameters of the pipeline. Every value names its source in the thesis
# (the thesis; its tables as printed are in paper_tables/) or says why it was chosen where the thesis is silent.
# Validated once at the start of every stage (snake_trex.config); unknown keys fail.

env:
  task: snake              # the thesis' robot; a Gymnasium MuJoCo id in calibration/ (docs/calibration.md)
  episode_length: 1000     # Λ = 1000 steps per episode (4.1)
  timestep: 0.01           # silent; chosen by measurement (docs/environment.md "Physics substep")
  frame_skip: 5            # 0.01 s x 5 = 0.05 s control step, 20 Hz as the original environment
  a1: 0.2                  # eq. 2.28a, a1 = 0.2 (2.4.3)
  a2: 0.2                  # eq. 2.28a, a2 = 0.2 (2.4.3)
  b1: 0.6                  # eq. 2.29a, b1 = 0.6 (2.4.3)
  r_max: 1.0               # eq. 2.29a; the maximum power return over 1000 steps in table 5.3 implies 1
  time_feature: false      # no time feature in the policies' observation (the thesis; refused for the snake)

demonstrator:              # table A.1 (PPO1 names -> SB3, see snake_trex.rl.ppo)
  total_timesteps: 1500000 # max_timesteps 1.5 million (A.1, 4.1)
  n_steps_total: 2048      # timesteps_per_actorbatch 2048 = n_steps x n_envs (A.1)
  clip_range: 0.2          # clip_param (A.1), annealed linearly (schedule)
  ent_coef: 0.0            # entcoeff (A.1)
  n_epochs: 10             # optim_epochs (A.1)
  learning_rate: 0.0003    # optim_stepsize 3e-4 (A.1), annealed linearly (schedule)
  batch_size: 64           # optim_batchsize (A.1)
  gamma: 0.99              # gamma (A.1)
  gae_lambda: 0.95         # lam (A.1)
  schedule: linear         # schedule (A.1): step size and clip range decay to 0
  n_envs: 8                # silent; vectorised for speed (docs/rl.md "Speed"); batch stays 2048
  vec_env: threads         # silent; one process, the second half of the snakes' physics in a
                           # worker thread: same results as dummy (docs/rl.md "Speed")
  update: numpy            # silent; PPO's update in numpy, same algorithm, float32 rounding
                           # differs from SB3's (torch: byte-identical); docs/pipeline.md
  inference: numpy         # silent; the roll-out's policy forward pass in numpy, same noise,
                           # float32 rounding differs from SB3's (torch: SB3's); docs/pipeline.md
  net_arch: [64, 64]       # PPO1 MlpPolicy default: 2 x 64 tanh
  log_std_init: 0.0
  vf_coef: 0.5             # silent; SB3 default
  max_grad_norm: 0.5       # silent; SB3 default (PPO1 did not clip gradients)
  clip_obs: 5.0            # PPO1's observation normalisation clipped to +-5
  seed: 0                  # silent; the thesis trained one demonstrator
  checkpoint_every: 5000   # checkpoint every 5000th timestep, 300 in all (4.1)
  curriculum:              # warm-up from 2.4.1; per-episode cycling from the original env code
    warmup_episodes: 100   # "during the first 100 episodes the velocity is kept at 0.1 m/s"
    warmup_velocity: 0.1
    cycle: [0.05, 0.10, 0.15, 0.20, 0.25]  # "from 0.05 to 0.25 m/s" in steps of 0.05

rollout:                   # demonstrations (4.1 steps 2-4) and agent evaluation (5.2)
  steps: 1000              # one episode of Λ = 1000 steps (4.1)
  target_velocity: 0.1     # silent; 0.1 m/s, the curriculum's warm-up value (docs/rl.md "Demonstrations")
  deterministic: false     # silent; sampled actions (docs/rl.md "Demonstrations")
  seed: 0                  # silent
  workers: 2               # silent; processes sharing the checkpoints out (same results for any number)

noise_rollout:             # beyond the thesis; D-REX (Brown et al. 2019), issue 20: the last
                           # checkpoint with ε-greedy noise, at rollout's steps and velocity
  levels: [0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45,
           0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95]
                           # D-REX's MuJoCo noise_range np.arange(0., 1.0, 0.05): 20 levels
  episodes_per_level: 5    # D-REX's MuJoCo num_trajs 5 per level
  seed: 0                  # silent; roll-out j has seed + j, as the checkpoints' roll-outs

data:                      # 4.1
  n_train: 200             # N_train = 200 (4.1)
  n_test: 100              # N_test = 100 (4.1)
  n_sub: 100               # n = 100 sub-trajectories per training trajectory (4.1)
  sub_len: 50              # λ = 50 (4.1)

reward_net:                # 4.2-4.3, table A.3
  approaches: [pair, triplet, naive_triplet]  # the three approaches of chapter 5
  seeds: [0, 1, 2]         # "over 3 seeds" (tables 5.1, 5.2, A.4-A.7)
  split_ratio: 0.9         # split_ratio 0.9 (A.3, 4.3)
  epochs: 15               # epochs 15 (A.3)
  lr: 0.00005              # lr 5e-5 (A.3)
  optimizer: adam          # adam (A.3)
  batch_size: 64           # silent; docs/preference.md
  loss: thesis_bce         # sigmoid + BCE per member (4.3); bradley_terry is T-REX's
  keep: best_val_loss      # silent; docs/preference.md
  matmul_precision: highest # silent; plain float32 products, the same bytes on any x86 CPU (docs/pipeline.md)
  input_normalization: none  # silent; none | zscore (mitigation study, docs/rl.md)
  weight_decay: 0.0          # silent; Adam L2 (T-REX's MuJoCo nets used 0.01; mitigation study)
  inputs: observation       # r̂ of the reached state s' (4.3); beyond the thesis, issue 28:
                            # observation_action (s', a; T-REX's include_action) | transition (s, s')
  masked_inputs: []         # silent; issue 20 / docs/rl.md: snake input groups R̂ may not read ([] = thesis)
  demonstrations: checkpoints  # the thesis' (4.2); noise | mixed: beyond the thesis; D-REX, issue 20
  noise_margin: 0.3          # beyond the thesis; D-REX, issue 20: its MuJoCo min_noise_margin
                             # (least ε gap in a noise tuple; noise | mixed only)

extension_listwise:        # beyond the thesis (issue 27, item 6; docs/preference.md): nets of the
                           # thesis' approaches with a listwise loss on reward_net's demonstrations,
                           # seeds and every other setting; nets only, repro/extension/listwise.md
  loss: plackett_luce      # the thesis' outlook's "more sophisticated ranking losses"; Bradley-Terry
                           # over a pair, the labels' order over a triplet (docs/preference.md)
  approaches: [pair, triplet, naive_triplet]  # the three of chapter 5, each beside its thesis-loss nets

policy:                    # table A.2 and 5.2
  total_timesteps: 1000000 # max_timesteps 1 million (A.2, 5.2)
  n_steps_total: 2048      # timesteps_per_actorbatch (A.2)
  clip_range: 0.2          # clip_param (A.2)
  ent_coef: 0.0            # entcoeff (A.2)
  n_epochs: 10             # optim_epochs (A.2)
  learning_rate: 0.0003    # optim_stepsize (A.2)
  batch_size: 64           # optim_batchsize (A.2)
  gamma: 0.99              # gamma (A.2)
  gae_lambda: 0.95         # lam (A.2)
  schedule: linear         # schedule (A.2)
  n_envs: 8                # silent; as the demonstrator
  vec_env: threads         # silent; as the demonstrator
  update: numpy            # silent; as the demonstrator
  inference: numpy         # silent; as the demonstrator, and the learned reward R̂ in numpy too
  net_arch: [64, 64]       # as the demonstrator
  log_std_init: 0.0
  vf_coef: 0.5             # SB3 default
  max_grad_norm: 0.5       # SB3 default
  clip_obs: 5.0            # as the demonstrator
  agents: [0, 1, 2, 3, 4]  # five agents a = 0..4 (5.2); agent a is also its PPO seed
  normalize_reward: true   # silent; T-REX's running-std normalisation, clipped to +-10
  min_distance: 1.0        # section 5 keeps nets whose policy moved >= 1 m in 1000 steps
  # The agent's reward beyond one net's r̂: silent in the thesis; compared in the
  # mitigation study (docs/rl.md, repro/study/)
  reward_ensemble: single  # single (the thesis: one net per agent) | mean | lower_bound
  ensemble_std_weight: 1.0 # lower_bound = mean - w * std over the approach's nets
  reward_bound: none       # none | demonstrations (clip r̂ to the training demos' range)
  ctrl_cost: 0.0           # T-REX's MuJoCo control cost c * |a|^2; the thesis has none
  net_normalization: none  # none (the thesis) | running_std: T-REX's per-net r̂ / running std of r̂
  net_clip: 10.0           # T-REX's clip of each normalised r̂ (used by running_std only)
  # Evaluation (5.2): the thesis rolls each agent out once; we separate learning from noise
  evaluation_seeds: [0, 1, 2, 3, 4]  # one episode per seed and protocol
  table_protocol: mean_action  # fills tables 5.3/5.4: the policy's mean action shows what it
                               # learned; sampled actions (reported beside) add noise drift

controls:                  # what "learned nothing" and "learned from r" look like (docs/rl.md)
  kinds: [untrained, untrained_log_std_0, ground_truth]
  seed: 0

relabel:                   # beyond the thesis (issue 20 (h), docs/rl.md "Relabelling"): a scripted
                           # teacher labels the agent's own snippets during its training
  rounds: 0                # 0: the thesis' offline R̂; k: k rounds between k + 1 equal blocks
  pairs_per_round: 100     # agent snippet vs demonstration snippet, preferred by Σ r (eq. 2.30a)
  episodes_per_round: 2    # the agent's sampled roll-outs the snippets are cut from
  epochs: 1                # fine-tuning epochs per round over the net's tuples + all labels
  seed: 0                  # roll-out seeds, snippets and fine-tuning seeds of the rounds

evaluation:                # 5.1, 5.3
  random_permutations: 10000  # silent; size of the random-ranking NDCG distribution
  random_seed: 0              # silent

selection:                 # beyond the thesis: section 5's 1 m rule (policy.min_distance), measured
                           # per approach by the controls stage (repro/controls.md)
  confidence: 0.95         # of the Wilson score interval of each approach's pass rate
