# The method, one stage per step (docs/pipeline.md). Parameters: params.yaml.
# Source deps: every file a stage's `repro` command can reach (tests/test_dvc_deps.py).
# Large artifacts (data/, models/) are DVC-cached; small results under repro/ are
# `cache: false` and committed to git.
stages:
  demonstrate:
    cmd: repro demonstrate --out data/checkpoints --no-progress
    deps:
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_envs.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/rl.py
      - src/snake_trex/config.py
      - src/snake_trex/envs
      - src/snake_trex/io.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/checkpoints.py
      - src/snake_trex/rl/curves.py
      - src/snake_trex/rl/demonstrator.py
      - src/snake_trex/rl/ppo.py
      - src/snake_trex/rl/ppo_config.py
      - src/snake_trex/rl/ppo_maths.py
      - src/snake_trex/rl/ppo_update.py
      - src/snake_trex/rl/vec_env.py
    params:
      - env
      - demonstrator
    outs:
      - data/checkpoints

  rollout:
    cmd: >-
      repro rollout --checkpoints data/checkpoints --out data/demonstrations.npz
      --summary repro/metrics/demonstrations.json --curve repro/curves/demonstrator.tsv
      --no-progress
    deps:
      - data/checkpoints
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_envs.py
      - src/snake_trex/commands/_metrics.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/rl.py
      - src/snake_trex/config.py
      - src/snake_trex/envs
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/preference/trajectories.py
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/actor.py
      - src/snake_trex/rl/checkpoints.py
      - src/snake_trex/rl/ppo.py
      - src/snake_trex/rl/ppo_config.py
      - src/snake_trex/rl/ppo_maths.py
      - src/snake_trex/rl/ppo_update.py
      - src/snake_trex/rl/rollout.py
      - src/snake_trex/rl/vec_env.py
    params:
      - env
      - rollout
    outs:
      - data/demonstrations.npz
    metrics:
      - repro/metrics/demonstrations.json:
          cache: false
    plots:  # a plot, not an uncached out: DVC's run-cache keeps only such stages
      - repro/curves/demonstrator.tsv:
          cache: false

  reward_net:
    matrix:
      approach: ${reward_net.approaches}
      seed: ${reward_net.seeds}
    cmd: >-
      repro train-reward --approach ${item.approach} --seed ${item.seed}
      --demonstrations data/demonstrations.npz
      --out models/reward/${item.approach}_${item.seed}.pt
      --metrics repro/metrics/reward/${item.approach}_${item.seed}.json --no-progress
    deps:
      - data/demonstrations.npz
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_demonstrations.py
      - src/snake_trex/commands/_metrics.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/reward.py
      - src/snake_trex/config.py
      - src/snake_trex/envs/__init__.py
      - src/snake_trex/envs/input_groups.py
      - src/snake_trex/envs/task_ids.py
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/preference
      - src/snake_trex/registry.py
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/ppo_config.py
    params:
      - data
      - reward_net
    outs:
      - models/reward/${item.approach}_${item.seed}.pt
    metrics:
      - repro/metrics/reward/${item.approach}_${item.seed}.json:
          cache: false

  ranking:
    cmd: repro evaluate-ranking --demonstrations data/demonstrations.npz --reward-dir models/reward
    deps:
      - data/demonstrations.npz
      - models/reward
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_demonstrations.py
      - src/snake_trex/commands/_metrics.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/reward.py
      - src/snake_trex/config.py
      - src/snake_trex/envs/__init__.py
      - src/snake_trex/envs/input_groups.py
      - src/snake_trex/envs/task_ids.py
      - src/snake_trex/evaluation
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/preference
      - src/snake_trex/registry.py
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/ppo_config.py
    params:
      - data
      - reward_net
      - evaluation
    metrics:
      - repro/metrics/ranking.json:
          cache: false

  # Beyond the thesis (issue 27, item 6; docs/preference.md "The listwise extension page"):
  # the thesis' approaches with extension_listwise.loss, on the same demonstrations, seeds
  # and settings as reward_net; nets only, on a page of their own beside tables 5.1, 5.2,
  # 5.5, 5.6 (repro/extension/), never in repro/tables/ (the audit does not read it).
  reward_net_listwise:
    matrix:
      approach: ${extension_listwise.approaches}
      seed: ${reward_net.seeds}
    cmd: >-
      repro train-reward --listwise --approach ${item.approach} --seed ${item.seed}
      --demonstrations data/demonstrations.npz
      --out models/reward_listwise/${item.approach}_${item.seed}.pt
      --metrics repro/extension/listwise/reward/${item.approach}_${item.seed}.json
      --no-progress
    deps:
      - data/demonstrations.npz
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_demonstrations.py
      - src/snake_trex/commands/_metrics.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/reward.py
      - src/snake_trex/config.py
      - src/snake_trex/envs/__init__.py
      - src/snake_trex/envs/input_groups.py
      - src/snake_trex/envs/task_ids.py
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/preference
      - src/snake_trex/registry.py
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/ppo_config.py
    params:
      - data
      - reward_net
      - extension_listwise
    outs:
      - models/reward_listwise/${item.approach}_${item.seed}.pt
    metrics:
      - repro/extension/listwise/reward/${item.approach}_${item.seed}.json:
          cache: false

  ranking_listwise:
    cmd: >-
      repro evaluate-ranking --listwise --demonstrations data/demonstrations.npz
      --reward-dir models/reward_listwise --out repro/extension/listwise/ranking.json
    deps:
      - data/demonstrations.npz
      - models/reward_listwise
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_demonstrations.py
      - src/snake_trex/commands/_metrics.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/reward.py
      - src/snake_trex/config.py
      - src/snake_trex/envs/__init__.py
      - src/snake_trex/envs/input_groups.py
      - src/snake_trex/envs/task_ids.py
      - src/snake_trex/evaluation
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/preference
      - src/snake_trex/registry.py
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/ppo_config.py
    params:
      - data
      - reward_net
      - extension_listwise
      - evaluation
    metrics:
      - repro/extension/listwise/ranking.json:
          cache: false

  listwise_page:
    cmd: >-
      repro listwise-page --thesis repro/metrics/ranking.json
      --listwise repro/extension/listwise/ranking.json
      --out repro/extension/listwise.md --csv repro/extension/listwise.csv
    deps:
      - repro/metrics/ranking.json
      - repro/extension/listwise/ranking.json
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/extension.py
      - src/snake_trex/config.py
      - src/snake_trex/envs/__init__.py
      - src/snake_trex/envs/input_groups.py
      - src/snake_trex/envs/task_ids.py
      - src/snake_trex/evaluation/__init__.py
      - src/snake_trex/evaluation/intervals.py
      - src/snake_trex/evaluation/selection.py
      - src/snake_trex/io.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/report/__init__.py
      - src/snake_trex/report/builders.py
      - src/snake_trex/report/listwise.py
      - src/snake_trex/report/markdown.py
      - src/snake_trex/report/tables.py
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/ppo_config.py
    params:
      - reward_net.loss
      - reward_net.approaches
      - reward_net.seeds
      - extension_listwise
    outs:
      - repro/extension/listwise.md:
          cache: false
      - repro/extension/listwise.csv:
          cache: false

  policy:
    matrix:
      approach: ${reward_net.approaches}
      agent: ${policy.agents}
    cmd: >-
      repro train-policy --approach ${item.approach} --agent ${item.agent}
      --reward-dir models/reward --demonstrations data/demonstrations.npz --out models/policy
      --no-progress
    deps:
      - models/reward
      - data/demonstrations.npz
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_envs.py
      - src/snake_trex/commands/_demonstrations.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/rl.py
      - src/snake_trex/config.py
      - src/snake_trex/envs
      - src/snake_trex/io.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/approaches.py
      - src/snake_trex/preference/labels.py
      - src/snake_trex/preference/losses.py
      - src/snake_trex/preference/noise_ranking.py
      - src/snake_trex/preference/prefnet.py
      - src/snake_trex/preference/relabel.py
      - src/snake_trex/preference/reward_inputs.py
      - src/snake_trex/preference/subtrajectories.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/preference/training.py
      - src/snake_trex/preference/trajectories.py
      - src/snake_trex/registry.py
      - src/snake_trex/rl
    params:
      - env
      - data
      - rollout.target_velocity
      - rollout.steps
      - reward_net
      - policy
      - relabel
    outs:
      - models/policy/${item.approach}_${item.agent}

  evaluate_policy:
    matrix:
      approach: ${reward_net.approaches}
      agent: ${policy.agents}
    cmd: >-
      repro evaluate-policy --policy models/policy/${item.approach}_${item.agent}
      --out repro/metrics/policy/${item.approach}_${item.agent}.json
      --curve repro/curves/policy/${item.approach}_${item.agent}.tsv
    deps:
      - models/policy/${item.approach}_${item.agent}
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_envs.py
      - src/snake_trex/commands/_metrics.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/rl.py
      - src/snake_trex/config.py
      - src/snake_trex/envs
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/reward_inputs.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/preference/trajectories.py
      - src/snake_trex/rl
    params:
      - env
      - rollout
      - policy.min_distance
      - policy.evaluation_seeds
      - policy.table_protocol
    plots:  # a plot, not an uncached out: DVC's run-cache keeps only such stages
      - repro/curves/policy/${item.approach}_${item.agent}.tsv:
          cache: false
    metrics:
      - repro/metrics/policy/${item.approach}_${item.agent}.json:
          cache: false

  control:
    matrix:
      kind: ${controls.kinds}
    cmd: >-
      repro train-control --kind ${item.kind} --out models/control --no-progress
    deps:
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_envs.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/rl.py
      - src/snake_trex/config.py
      - src/snake_trex/envs
      - src/snake_trex/io.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/prefnet.py
      - src/snake_trex/preference/reward_inputs.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/preference/trajectories.py
      - src/snake_trex/rl
    params:
      - env
      - rollout.target_velocity
      - policy
      - controls
    outs:
      - models/control/${item.kind}

  evaluate_control:
    matrix:
      kind: ${controls.kinds}
    cmd: >-
      repro evaluate-policy --policy models/control/${item.kind}
      --out repro/metrics/control/${item.kind}.json
      --curve repro/curves/control/${item.kind}.tsv
    deps:
      - models/control/${item.kind}
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_envs.py
      - src/snake_trex/commands/_metrics.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/rl.py
      - src/snake_trex/config.py
      - src/snake_trex/envs
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/reward_inputs.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/preference/trajectories.py
      - src/snake_trex/rl
    params:
      - env
      - rollout
      - policy.min_distance
      - policy.evaluation_seeds
      - policy.table_protocol
    plots:  # a plot, not an uncached out: DVC's run-cache keeps only such stages
      - repro/curves/control/${item.kind}.tsv:
          cache: false
    metrics:
      - repro/metrics/control/${item.kind}.json:
          cache: false

  probe:
    cmd: >-
      repro probe --demonstrations data/demonstrations.npz --reward-dir models/reward
      --policy-dir models/policy --out repro/probe/probe.csv
    deps:
      - data/demonstrations.npz
      - models/reward
      - models/policy
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_demonstrations.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/evaluation.py
      - src/snake_trex/config.py
      - src/snake_trex/envs
      - src/snake_trex/evaluation
      - src/snake_trex/io.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/prefnet.py
      - src/snake_trex/preference/reward_inputs.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/preference/trajectories.py
      - src/snake_trex/rl
    params:
      - env
      - rollout
      - data
      - reward_net
      - policy
    plots:  # a table, declared a plot so that DVC's run-cache keeps the stage
      - repro/probe/probe.csv:
          cache: false

  tables:
    cmd: repro make-tables
    deps:
      - repro/metrics/ranking.json
      - repro/metrics/policy
      - repro/metrics/demonstrations.json
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/report.py
      - src/snake_trex/config.py
      - src/snake_trex/envs/__init__.py
      - src/snake_trex/envs/input_groups.py
      - src/snake_trex/envs/task_ids.py
      - src/snake_trex/evaluation
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/report
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/ppo_config.py
    params:
      - data
      - reward_net
      - policy
    outs:
      - repro/tables:
          cache: false

  figures:
    cmd: repro make-figures
    deps:
      - repro/metrics/ranking.json
      - repro/metrics/policy
      - repro/metrics/demonstrations.json
      - repro/curves
      - repro/probe/probe.csv
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/report.py
      - src/snake_trex/config.py
      - src/snake_trex/envs/__init__.py
      - src/snake_trex/envs/input_groups.py
      - src/snake_trex/envs/task_ids.py
      - src/snake_trex/evaluation
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/report
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/curves.py
      - src/snake_trex/rl/ppo_config.py
    params:
      - data
      - reward_net
      - policy
      - controls
    outs:
      - repro/figures:
          cache: false

  compare:
    cmd:
      - >-
        repro compare-tables --regenerated-dir repro/tables --format markdown
        --output repro/comparison.md --no-fail
      - >-
        repro compare-tables --regenerated-dir repro/tables/unfiltered --format markdown
        --output repro/comparison_unfiltered.md --no-fail
    deps:
      - repro/tables
      - paper_tables
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/audit
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/compare.py
      - src/snake_trex/evaluation
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/report
    outs:
      - repro/comparison.md:
          cache: false
      - repro/comparison_unfiltered.md:
          cache: false

  media:
    cmd: repro media --out repro/media
    deps:
      - data/checkpoints
      - repro/metrics/demonstrations.json
      - models/policy
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/media.py
      - src/snake_trex/config.py
      - src/snake_trex/envs
      - src/snake_trex/io.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/report/__init__.py
      - src/snake_trex/report/media.py
      - src/snake_trex/rl
    params:
      - env
      - rollout
      - reward_net.approaches
      - policy.agents
      - policy.evaluation_seeds
    outs:
      - repro/media:
          cache: false

  controls:
    # study 2's protocols.csv: which protocol and initial std the printed rows fit (issue 20)
    cmd: repro audit-controls --protocols studies/paper_scale/results/protocols.csv
    deps:
      - repro/metrics/policy
      - repro/metrics/control
      - paper_tables
      - studies/paper_scale/results/protocols.csv
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/_params.py
      - src/snake_trex/commands/evaluation.py
      - src/snake_trex/config.py
      - src/snake_trex/envs/__init__.py
      - src/snake_trex/envs/input_groups.py
      - src/snake_trex/envs/task_ids.py
      - src/snake_trex/evaluation
      - src/snake_trex/io.py
      - src/snake_trex/preference/__init__.py
      - src/snake_trex/preference/train_config.py
      - src/snake_trex/report
      - src/snake_trex/rl/__init__.py
      - src/snake_trex/rl/ppo_config.py
    params:
      - reward_net.approaches
      - policy.agents
      - policy.min_distance
      - policy.evaluation_seeds
      - controls
      - selection
    outs:
      - repro/controls.md:
          cache: false

  results:
    cmd: >-
      repro results-page --report repro/comparison.md --report repro/comparison_unfiltered.md
      --report repro/controls.md --out repro/results.md
    deps:
      - repro/tables
      - paper_tables
      - repro/comparison.md
      - repro/comparison_unfiltered.md
      - repro/controls.md
      - src/snake_trex/__init__.py
      - src/snake_trex/_kernels.py
      - src/snake_trex/audit
      - src/snake_trex/cli.py
      - src/snake_trex/commands/__init__.py
      - src/snake_trex/commands/_common.py
      - src/snake_trex/commands/report.py
      - src/snake_trex/io.py
      - src/snake_trex/pipeline/__init__.py
      - src/snake_trex/pipeline/provenance.py
      - src/snake_trex/report
    outs:
      - repro/results.md:
          cache: false

plots:
  - repro/curves/policy:
      x: timestep
      y: [learned_return, ground_truth_return, distance]
  - repro/curves/control:
      x: timestep
      y: [ground_truth_return, distance]
  - repro/curves/demonstrator.tsv:
      x: timestep
      y: [ground_truth_return, distance, target_velocity]
  - repro/figures/figure_5_2.png
  - repro/figures/figure_5_4.png
  - repro/figures/figure_5_5.png
