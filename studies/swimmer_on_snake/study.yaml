# Study 5 (issue 28, item 4): study 4's variants on the snake. Declared before any of study
# 4's variants had a result (docs/rl.md, "Study 5: study 4's variants on the snake"). Same
# machinery as studies 2-4 (../paper_scale/, ../remedies/, ../swimmer/): each variant is a
# DVC experiment of studies/swimmer_on_snake/dvc.yaml; unchanged stages come back from
# DVC's run-cache.
#
# Question: does a variant that makes T-REX's learned reward carry swimming on Swimmer-v5
# (study 4) make it carry the snake's forward locomotion too?
#
# Which variants run: a variant of study 4 that carries swimming (at least 2 of its 3
# Swimmer agents above the best training demonstration, study 4's yardstick passing) runs
# here, and `observation` (T-REX's recipe itself on the snake) runs beside any that does,
# as the reference. A variant study 4 does not carry is not run and its row says so.
#
# Base: ../../params.yaml (the snake, the thesis' demonstrator, roll-outs and PPO of table
# A.1) with T-REX's recipe: every key in which ../../calibration/params/swimmer_trex.yaml
# differs from swimmer_thesis.yaml, at swimmer_trex.yaml's value (the `scale` keys below,
# tested: tests/test_swimmer_on_snake.py), on 3 nets (seeds 0, 1, 2) and 3 agents (PPO
# seeds 0, 1, 2), every agent on the ensemble of the 3 nets, and the untrained and
# ground-truth controls on the same seeds. The variants set the same keys as study 4's.
#
# Criterion (`criterion: walks`, study 2's, snake_trex.report.study; fixed before the runs):
# an agent WALKS when its forward distance with the mean action is at least
# policy.min_distance (1 m) and its true return with the mean action is above the
# untrained control's mean plus 3 standard deviations.
#   primary:   the number of the 3 agents that walk;
#   secondary: their mean true return and forward distance with the mean action, and the
#              same with sampled actions.
# A variant carries the snake's locomotion when at least 2 of its 3 agents walk.
# Yardstick: the ground-truth control (3 agents of 1 M steps on the true reward, the same
# PPO settings and seeds); the study decides only where a majority of them walk. Beside the
# count: the IQM of the normalised score (R - untrained) / (ground truth - untrained) with
# its 95 % stratified-bootstrap interval (`statistics`); 3 agents are too few to order
# variants whose counts differ by one, and the table says so.

criterion: walks

# Only the variants named on the command line run (queue_variants.py, repro study-prewarm):
only_named: those study 4 carried, and observation beside them (docs/rl.md, Study 5)

statistics:                 # the IQM's bootstrap (as study 4's)
  bootstrap_reps: 2000
  confidence: 0.95
  seed: 0

base: params.yaml           # relative to the repository's root

scale:                      # the study's params.yaml = the base with these keys
  data:
    sub_len: 40             # T-REX's recipe (swimmer_trex.yaml) from here ...
  reward_net:
    approaches: [trex_pair]
    loss: bradley_terry
    epochs: 80
    lr: 0.0001
    weight_decay: 0.02
    split_ratio: 0.8
    keep: last
    seeds: [0, 1, 2]
  policy:
    reward_ensemble: mean
    net_normalization: running_std
    ctrl_cost: 0.1          # ... to here
    agents: [0, 1, 2]
  controls:
    kinds: [untrained, ground_truth]

# Study 4's variants, key for key, in its order (the base first).
variants:
  observation:              # T-REX's recipe on the snake, R̂(s)
    within_thesis: false
    set: {}
  observation_action:       # T-REX's own include_action
    within_thesis: false
    set:
      reward_net.inputs: observation_action
  transition:               # R̂(s, s'): a reward that can see motion
    within_thesis: false
    set:
      reward_net.inputs: transition
  relabel:                  # a scripted teacher labels the agent's own snippets against
    within_thesis: false    #     demonstration snippets: 9 x 100 = 900 labels, every net
    set:
      relabel.rounds: 9
      relabel.pairs_per_round: 100
  drex:                     # D-REX's noise-ranked roll-outs of the last training checkpoint,
    within_thesis: false    #     the thesis' agent side (one net per agent)
    set:
      reward_net.demonstrations: noise
      policy.reward_ensemble: single
      policy.net_normalization: none
      policy.ctrl_cost: 0.0
  drex_trex_wrapper:        # D-REX inside T-REX's wrapper
    within_thesis: false
    set:
      reward_net.demonstrations: noise
