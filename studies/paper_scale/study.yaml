# Study 2 of the learned-reward RL on the snake (issue 20): the paper-scale study.
# Declared before any of its runs; docs/rl.md "Study 2" explains it. Each variant is a
# DVC experiment of studies/paper_scale/dvc.yaml (`make study`, studies/paper_scale/queue_variants.py):
# `dvc exp run --queue -n <variant> -S <key>=<value> ...`, their stages two at a time
# (`make study`); unchanged stages come back from DVC's run-cache.
#
# Question: which choice lets agents trained on a learned reward R̂ learn forward
# locomotion at the thesis' scale (1 M agent steps, table A.2)?
#
# Criterion (fixed here, before the runs; snake_trex.report.study):
#   an agent WALKS when, with its mean action (mean over policy.evaluation_seeds), it
#   moves >= policy.min_distance (1 m) AND its ground-truth return exceeds the untrained
#   control's mean by more than 3 std (the untrained agents of the same PPO seeds and
#   initial std, all their mean-action evaluation episodes pooled).
#   primary:   the number of walking agents;
#   secondary: the agents' mean ground-truth return with the mean action.
#   Never closeness to the thesis' printed numbers.
# Yardstick: the ground-truth control, trained for the same 1 M steps with the same PPO
# settings and seeds in every experiment (it re-runs only where a variant changes its
# settings). A variant's result counts only where the yardstick passes: a majority of
# the ground-truth agents walk.
#
# Every variant runs on the same seeds (PPO seed = agent index 0, 1, 2; reward nets of
# seeds 0, 1, 2; one demonstrator of seed 0) and differs from `baseline` only in the
# keys it lists.
#
# Stage A (screen): every variant below on the Pair approach, 3 agents (agent a on net a;
# ensembles on all three nets). Stage B (confirm): the best variants of stage A that
# have >= 2 of 3 walking agents, on all three approaches with 5 agents each (`stage_b`).
# Variants that need more than the thesis allows (within_thesis: false) can only become
# an extension profile of their own, never the default of params.yaml.

criterion: walks            # the criterion above (snake_trex.report.study.CRITERIA)

scale:                      # the study's params.yaml = ../../params.yaml with these keys
  demonstrator:
    log_std_init: -1.0      # the default when the study ran (std 0.37; issue 29 made it 1.0)
  reward_net:
    approaches: [pair]
    matmul_precision: medium  # the default when the study ran (issue 29 made it highest)
  policy:
    agents: [0, 1, 2]
    log_std_init: -1.0      # as the demonstrator
  controls:
    kinds: [untrained, ground_truth]

stage_b:
  reward_net:
    approaches: [pair, triplet, naive_triplet]
  policy:
    agents: [0, 1, 2, 3, 4]

# In the order they are queued: the reference and what the evidence points to first.
variants:
  baseline:                 # the thesis' set-up as params.yaml has it
    within_thesis: true
    set: {}
  std1:                     # (a) PPO1's initial std 1.0 (the thesis ran PPO1)
    within_thesis: true
    set:
      demonstrator.log_std_init: 0.0
      policy.log_std_init: 0.0
  bradley_terry:            # the calibration's key piece: T-REX's loss alone
    within_thesis: false
    set:
      reward_net.loss: bradley_terry
  trex_wrapper:             # (b) T-REX's recipe around the thesis' labels: ensemble of the
    within_thesis: false    #     approach's nets, per-net running-std r̂, clip 10, ctrl cost 0.1
    set:
      policy.reward_ensemble: mean
      policy.net_normalization: running_std
      policy.net_clip: 10.0
      policy.ctrl_cost: 0.1
  deterministic:            # (f) mean-action roll-outs of the checkpoints (the tau row)
    within_thesis: true
    set:
      rollout.deterministic: true
  trex_recipe:              # (b) with T-REX's loss: its whole recipe but its labels
    within_thesis: false
    set:
      reward_net.loss: bradley_terry
      policy.reward_ensemble: mean
      policy.net_normalization: running_std
      policy.net_clip: 10.0
      policy.ctrl_cost: 0.1
  trex_wrapper_std1:        # (c) (b) with the initial std of (a)
    within_thesis: false
    set:
      demonstrator.log_std_init: 0.0
      policy.log_std_init: 0.0
      policy.reward_ensemble: mean
      policy.net_normalization: running_std
      policy.net_clip: 10.0
      policy.ctrl_cost: 0.1
  deterministic_trex_wrapper:  # (f) with (b)
    within_thesis: false
    set:
      rollout.deterministic: true
      policy.reward_ensemble: mean
      policy.net_normalization: running_std
      policy.net_clip: 10.0
      policy.ctrl_cost: 0.1
  bound_to_demonstrations:  # (d) the 300 k screen's best, at 1 M
    within_thesis: true
    set:
      policy.reward_bound: demonstrations
  no_reward_normalization:  # (d) the 300 k screen's second, at 1 M
    within_thesis: true
    set:
      policy.normalize_reward: false

# Declared, not yet built: they need code the pipeline does not have yet (issue 20).
#   (e) D-REX demonstrations: noise-injected roll-outs of the best checkpoint, ranked by
#       noise level, alone and mixed with the checkpoints' demonstrations;
#   (g) attribution of r̂ to input groups on demonstration and agent states, and R̂
#       without the groups it names;
#   (h) iterative relabelling by a scripted teacher within a label budget of 1,000.
