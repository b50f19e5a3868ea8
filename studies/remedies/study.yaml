# Study 3 of the learned-reward RL (issue 20): the remedies beyond the thesis' offline
# setting, at the thesis' scale. Declared before any of its runs; docs/rl.md "Study 3"
# explains it. Same machinery as study 2 (../paper_scale/): each variant is a DVC
# experiment of studies/remedies/dvc.yaml (`make study STUDY=remedies`,
# studies/remedies/queue_variants.py), two at a time; unchanged stages come back from
# DVC's run-cache. Its pipeline adds D-REX's noise roll-outs (repro rollout-noise).
#
# Question: study 2 found no choice within T-REX's and the thesis' offline recipe that
# lets agents trained on R̂ walk. Do the remedies the evidence points to beyond it?
#   - R̂ without the input groups the agents exploit (study 2's attribution: heading and
#     servo forces explain most of every agent's learned-return advantage);
#   - demonstrations that carry speed: D-REX's noise-ranked roll-outs of the last
#     checkpoint, alone and mixed with the checkpoints' demonstrations;
#   - iterative relabelling: a scripted teacher (ground-truth return of λ-step snippets)
#     labels the agent's own snippets against demonstration snippets during its training,
#     within a label budget of 1,000 (a tenth of the 10,000 offline pairs).
#
# Criterion (the same as study 2's, fixed before the runs; snake_trex.report.study):
#   an agent WALKS when, with its mean action (mean over policy.evaluation_seeds), it
#   moves >= policy.min_distance (1 m) AND its ground-truth return exceeds the untrained
#   control's mean by more than 3 std (the untrained agents of the same PPO seeds and
#   initial std, all their mean-action evaluation episodes pooled).
#   primary:   the number of walking agents;
#   secondary: the agents' mean ground-truth return with the mean action.
#   Never closeness to the thesis' printed numbers.
# Yardstick: the ground-truth control, trained for the same 1 M steps with the same PPO
# settings and seeds in every experiment. A variant's result counts only where the
# yardstick passes: a majority of the ground-truth agents walk.
#
# Every variant runs on the same seeds as study 2 (PPO seed = agent index 0, 1, 2; reward
# nets of seeds 0, 1, 2; one demonstrator of seed 0) and differs from `baseline` only in
# the keys it lists. `baseline` is study 2's baseline again, on this study's code (its
# stages' code differs from study 2's, so DVC runs it anew; its numbers say whether the
# code change moved anything).
#
# Stage A (screen): every variant below on the Pair approach, 3 agents (agent a on net a;
# ensembles on all three nets). Stage B (confirm): the best variants of stage A that
# have >= 2 of 3 walking agents, on all three approaches with 5 agents each (`stage_b`);
# relabelling needs pairs, so a relabelling variant is confirmed on Pair alone.
# Every variant here needs more than the thesis allows (within_thesis: false): a winner
# can only become an extension profile of its own, never the default of params.yaml.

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

# In the order they are queued (the baseline first and alone: every other variant reuses
# its demonstrator, roll-outs and controls from the run-cache).
variants:
  baseline:                 # the thesis' set-up as params.yaml has it (= study 2's baseline)
    within_thesis: true
    set: {}
  relabel:                  # (h) 9 rounds x 100 pairs = 900 labels, one agent continued
    within_thesis: false    #     across the 10 blocks of 100 k steps
    set:
      relabel.rounds: 9
      relabel.pairs_per_round: 100
  masked_exploited:         # (g) R̂ without the groups study 2's attribution names
    within_thesis: false
    set:
      reward_net.masked_inputs: [heading, servo_forces]
  drex:                     # (e) D-REX's noise-ranked roll-outs of the last checkpoint alone
    within_thesis: false
    set:
      reward_net.demonstrations: noise
  drex_mixed:               # (e) the thesis' tuples plus D-REX's, no tuples across them
    within_thesis: false
    set:
      reward_net.demonstrations: mixed
  drex_trex_wrapper:        # (e) D-REX as published for MuJoCo: its labels inside T-REX's
    within_thesis: false    #     agent wrapper (ensemble, per-net running std, clip, ctrl cost)
    set:
      reward_net.demonstrations: noise
      policy.reward_ensemble: mean
      policy.net_normalization: running_std
      policy.net_clip: 10.0
      policy.ctrl_cost: 0.1
  relabel_trex_wrapper:     # (h) with T-REX's wrapper: every net of the ensemble relabelled
    within_thesis: false
    set:
      relabel.rounds: 9
      relabel.pairs_per_round: 100
      policy.reward_ensemble: mean
      policy.net_normalization: running_std
      policy.net_clip: 10.0
      policy.ctrl_cost: 0.1
