# Study 4 (issue 28, item 3): what makes a learned reward carry swimming? Declared before
# any of its runs (docs/calibration.md, "Study 4 on Swimmer", commit a0a86df). Same
# machinery as studies 2 and 3 (../paper_scale/, ../remedies/): each variant is a DVC
# experiment of studies/swimmer/dvc.yaml (`make study STUDY=swimmer`,
# studies/swimmer/queue_variants.py); unchanged stages come back from DVC's run-cache.
#
# Question: T-REX's recipe on Swimmer-v5: does some reward input or one of the remedies
# studies 2 and 3 tried on the snake make agents trained on R̂ swim, where the nets rank
# the demonstrations well?
#
# Base: ../../calibration/params/swimmer_trex.yaml as a whole (T-REX's labels, loss, net
# training and agent wrapper; the zoo's PPO) with the `scale` keys below: 3 nets (seeds
# 0, 1, 2), 3 agents (PPO seeds 0, 1, 2), every agent on the ensemble of the 3 nets, and
# the untrained and ground-truth controls on the same seeds. The demonstrations are the
# calibration's: the same demonstrator and roll-out params and seeds (tested:
# tests/test_study.py), so the same bytes as ../../calibration/data/swimmer/.
#
# Criterion (`criterion: swims`, snake_trex.report.study; fixed before the runs): an
# agent SWIMS when its ground-truth return with the mean action (mean over
# policy.evaluation_seeds) is above the best training demonstration's true return.
#   primary:   the number of the 3 agents that swim;
#   secondary: their mean true return and forward distance with the mean action, and
#              the same with sampled actions.
# A variant carries swimming when at least 2 of its 3 agents swim; each such variant then
# runs on the snake at 1 M steps with study 2's criterion and yardstick (issue 28, item 4).
# Yardstick: the ground-truth control (3 agents of 1 M steps on the true reward, the same
# PPO settings and seeds); the study decides only where a majority of them swim. Beside
# the count: the IQM of the normalised score (R - untrained) / (ground truth - untrained)
# with its 95 % stratified-bootstrap interval (`statistics`,
# snake_trex.evaluation.intervals); 3 agents are too few to order variants whose counts
# differ by one, and the table says so.

criterion: swims

statistics:                 # the IQM's bootstrap (swimmer_thesis.yaml's statistics)
  bootstrap_reps: 2000
  confidence: 0.95
  seed: 0

base: calibration/params/swimmer_trex.yaml   # relative to the repository's root

scale:                      # the study's params.yaml = the base with these keys
  reward_net:
    seeds: [0, 1, 2]
  policy:
    agents: [0, 1, 2]
  controls:
    kinds: [untrained, ground_truth]

# In the order they are queued (the base first and alone: every other variant reuses its
# demonstrator, roll-outs and controls from the run-cache). None is within the thesis.
variants:
  observation:              # the base (reward_net.inputs: observation): T-REX's recipe
    within_thesis: false    #     as the calibration runs it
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
    within_thesis: false    #     the thesis' agent side (one net per agent), as study 3's drex
    set:
      reward_net.demonstrations: noise
      policy.reward_ensemble: single
      policy.net_normalization: none
      policy.ctrl_cost: 0.0
  drex_trex_wrapper:        # D-REX inside T-REX's wrapper (ensemble, per-net running std,
    within_thesis: false    #     clip, control cost), as D-REX was published for MuJoCo
    set:
      reward_net.demonstrations: noise
