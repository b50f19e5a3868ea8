# Mitigation study of the learned-reward RL (issue 9). Declared before any result was
# looked at; the runner (run.py) refuses to change a finished variant's results.
#
# Question: which of the choices the thesis leaves open lets agents trained on a
# learned reward R̂ learn forward locomotion?
#
# Selection criterion (fixed here, before the runs):
#   primary:   number of agents whose mean-action distance (mean over the evaluation
#              seeds, policy.evaluation_seeds) is >= 1 m;
#   secondary: mean ground-truth return of the mean-action evaluation over the agents.
#   Never closeness to the thesis' printed numbers.
# Every variant runs on the same agent seeds (PPO seed = agent index) and the same
# demonstrator checkpoints; a variant differs from `baseline` only in the keys it lists.
#
# Scale: `policy.total_timesteps` below (shorter than the thesis' 1 M; PPO's linear
# schedules anneal to 0 at the end of every run, and the curves are kept to show
# whether the returns have settled). Stage A screens every variant on the Pair approach;
# stage B runs the best of stage A by the criterion, and the baseline, on the
# Triplet and NaiveTriplet approaches.
scale:
  # Added with issue 12, when params.yaml moved PPO's update and roll-out forward pass to
  # numpy: the study ran SB3's, and `update: torch` is byte-identical to it, so a re-run
  # reproduces it.
  demonstrator:
    update: torch
    inference: torch
  policy:
    total_timesteps: 300000
    agents: [0, 1, 2]
    update: torch
    inference: torch
approaches_a: [pair]
approaches_b: [triplet, naive_triplet]
n_best: 1

# Controls through the same stage code at the study's scale.
controls: [untrained, untrained_log_std_0, ground_truth]

variants:
  baseline: {}                                   # the thesis' set-up as params.yaml has it
  zscore_inputs:                                 # PrefNet on z-scored states
    reward_net: {input_normalization: zscore}
  weight_decay:                                  # T-REX's MuJoCo nets: L2 0.01
    reward_net: {weight_decay: 0.01}
  ensemble_mean:                                 # mean of the approach's 3 nets
    policy: {reward_ensemble: mean}
  ensemble_lower_bound:                          # mean - 1 std over the 3 nets
    policy: {reward_ensemble: lower_bound, ensemble_std_weight: 1.0}
  bound_to_demonstrations:                       # r̂ clipped to the training demos' range
    policy: {reward_bound: demonstrations}
  ctrl_cost:                                     # T-REX's control cost, c |a|^2
    policy: {ctrl_cost: 0.05}
  no_reward_normalization:                       # raw r̂ instead of T-REX's running std
    policy: {normalize_reward: false}
  rollout_velocity_0.15:                         # demonstrations (and agents) at 0.15 m/s
    rollout: {target_velocity: 0.15}
  rollout_velocity_0.25:                         # at 0.25 m/s, the curriculum's fastest
    rollout: {target_velocity: 0.25}
