# The calibration's switch study (issue 19; its own pipeline since issue 27): the thesis'
# Pair set-up on HalfCheetah-v5 with one piece of T-REX's recipe switched in at a time, on
# the calibration's demonstrations and controls (../../calibration/). Declared in
# study.yaml; its committed results are of one run of 4113f5a (results/README.md).
# Written by studies/calibration_switches/generate.py: edit that, not this file. Paths are
# relative to this directory. Source deps: every file a stage's `repro` command can reach.
stages:
  reward_net_switch_labels_halfcheetah:
    matrix:
      approach: &id001
      - trex_pair
      seed:
      - 0
      - 1
      - 2
    cmd: repro train-reward --params params/halfcheetah_switch_labels.yaml --approach ${item.approach}
      --seed ${item.seed} --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz --out
      models/halfcheetah/switch_labels/reward/${item.approach}_${item.seed}.pt --metrics results/halfcheetah/reward/switch_labels/${item.approach}_${item.seed}.json
      --no-progress
    deps:
    - ../../calibration/data/halfcheetah/demonstrations.npz
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/reward.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/noise_ranking.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/training.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_switch_labels.yaml:
      - data
      - reward_net
    outs:
    - models/halfcheetah/switch_labels/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/halfcheetah/reward/switch_labels/${item.approach}_${item.seed}.json:
        cache: false
  ranking_switch_labels_halfcheetah:
    cmd: repro evaluate-ranking --params params/halfcheetah_switch_labels.yaml --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz
      --reward-dir models/halfcheetah/switch_labels/reward --out results/halfcheetah/ranking/switch_labels.json
    deps:
    - ../../calibration/data/halfcheetah/demonstrations.npz
    - models/halfcheetah/switch_labels/reward
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/reward.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/evaluation/__init__.py
    - ../../src/snake_trex/evaluation/metrics.py
    - ../../src/snake_trex/evaluation/ranking.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_switch_labels.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/halfcheetah/ranking/switch_labels.json:
        cache: false
  policy_switch_labels_halfcheetah:
    matrix: &id002
      approach: *id001
      agent:
      - 0
      - 1
      - 2
    cmd: repro train-policy --params params/halfcheetah_switch_labels.yaml --approach ${item.approach}
      --agent ${item.agent} --reward-dir models/halfcheetah/switch_labels/reward --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz
      --out models/halfcheetah/switch_labels/policy --no-progress
    deps:
    - models/halfcheetah/switch_labels/reward/${item.approach}_${item.agent}.pt
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_envs.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/rl.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/curriculum.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/model.py
    - ../../src/snake_trex/envs/rewards.py
    - ../../src/snake_trex/envs/snake.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/envs/tasks.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/noise_ranking.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/relabel.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/training.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/learned_reward.py
    - ../../src/snake_trex/rl/policy.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/relabel.py
    - ../../src/snake_trex/rl/reward_wrapper.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_switch_labels.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/halfcheetah/switch_labels/policy/${item.approach}_${item.agent}
  evaluate_switch_labels_halfcheetah:
    matrix: *id002
    cmd: repro evaluate-policy --params params/halfcheetah_switch_labels.yaml --policy models/halfcheetah/switch_labels/policy/${item.approach}_${item.agent}
      --out results/halfcheetah/metrics/switch_labels/${item.approach}_${item.agent}.json --curve results/halfcheetah/curves/switch_labels/${item.approach}_${item.agent}.tsv
    deps:
    - models/halfcheetah/switch_labels/policy/${item.approach}_${item.agent}
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_envs.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/rl.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/curriculum.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/model.py
    - ../../src/snake_trex/envs/rewards.py
    - ../../src/snake_trex/envs/snake.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/envs/tasks.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/learned_reward.py
    - ../../src/snake_trex/rl/policy.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/reward_wrapper.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_switch_labels.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/switch_labels/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/switch_labels/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_switch_loss_halfcheetah:
    matrix:
      approach: &id003
      - pair
      seed:
      - 0
      - 1
      - 2
    cmd: repro train-reward --params params/halfcheetah_switch_loss.yaml --approach ${item.approach} --seed
      ${item.seed} --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz --out models/halfcheetah/switch_loss/reward/${item.approach}_${item.seed}.pt
      --metrics results/halfcheetah/reward/switch_loss/${item.approach}_${item.seed}.json --no-progress
    deps:
    - ../../calibration/data/halfcheetah/demonstrations.npz
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/reward.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/noise_ranking.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/training.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_switch_loss.yaml:
      - data
      - reward_net
    outs:
    - models/halfcheetah/switch_loss/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/halfcheetah/reward/switch_loss/${item.approach}_${item.seed}.json:
        cache: false
  ranking_switch_loss_halfcheetah:
    cmd: repro evaluate-ranking --params params/halfcheetah_switch_loss.yaml --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz
      --reward-dir models/halfcheetah/switch_loss/reward --out results/halfcheetah/ranking/switch_loss.json
    deps:
    - ../../calibration/data/halfcheetah/demonstrations.npz
    - models/halfcheetah/switch_loss/reward
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/reward.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/evaluation/__init__.py
    - ../../src/snake_trex/evaluation/metrics.py
    - ../../src/snake_trex/evaluation/ranking.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_switch_loss.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/halfcheetah/ranking/switch_loss.json:
        cache: false
  policy_switch_loss_halfcheetah:
    matrix: &id004
      approach: *id003
      agent:
      - 0
      - 1
      - 2
    cmd: repro train-policy --params params/halfcheetah_switch_loss.yaml --approach ${item.approach} --agent
      ${item.agent} --reward-dir models/halfcheetah/switch_loss/reward --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz
      --out models/halfcheetah/switch_loss/policy --no-progress
    deps:
    - models/halfcheetah/switch_loss/reward/${item.approach}_${item.agent}.pt
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_envs.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/rl.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/curriculum.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/model.py
    - ../../src/snake_trex/envs/rewards.py
    - ../../src/snake_trex/envs/snake.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/envs/tasks.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/noise_ranking.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/relabel.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/training.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/learned_reward.py
    - ../../src/snake_trex/rl/policy.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/relabel.py
    - ../../src/snake_trex/rl/reward_wrapper.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_switch_loss.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/halfcheetah/switch_loss/policy/${item.approach}_${item.agent}
  evaluate_switch_loss_halfcheetah:
    matrix: *id004
    cmd: repro evaluate-policy --params params/halfcheetah_switch_loss.yaml --policy models/halfcheetah/switch_loss/policy/${item.approach}_${item.agent}
      --out results/halfcheetah/metrics/switch_loss/${item.approach}_${item.agent}.json --curve results/halfcheetah/curves/switch_loss/${item.approach}_${item.agent}.tsv
    deps:
    - models/halfcheetah/switch_loss/policy/${item.approach}_${item.agent}
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_envs.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/rl.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/curriculum.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/model.py
    - ../../src/snake_trex/envs/rewards.py
    - ../../src/snake_trex/envs/snake.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/envs/tasks.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/learned_reward.py
    - ../../src/snake_trex/rl/policy.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/reward_wrapper.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_switch_loss.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/switch_loss/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/switch_loss/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_switch_training_halfcheetah:
    matrix:
      approach: &id005
      - pair
      seed:
      - 0
      - 1
      - 2
    cmd: repro train-reward --params params/halfcheetah_switch_training.yaml --approach ${item.approach}
      --seed ${item.seed} --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz --out
      models/halfcheetah/switch_training/reward/${item.approach}_${item.seed}.pt --metrics results/halfcheetah/reward/switch_training/${item.approach}_${item.seed}.json
      --no-progress
    deps:
    - ../../calibration/data/halfcheetah/demonstrations.npz
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/reward.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/noise_ranking.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/training.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_switch_training.yaml:
      - data
      - reward_net
    outs:
    - models/halfcheetah/switch_training/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/halfcheetah/reward/switch_training/${item.approach}_${item.seed}.json:
        cache: false
  ranking_switch_training_halfcheetah:
    cmd: repro evaluate-ranking --params params/halfcheetah_switch_training.yaml --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz
      --reward-dir models/halfcheetah/switch_training/reward --out results/halfcheetah/ranking/switch_training.json
    deps:
    - ../../calibration/data/halfcheetah/demonstrations.npz
    - models/halfcheetah/switch_training/reward
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/reward.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/evaluation/__init__.py
    - ../../src/snake_trex/evaluation/metrics.py
    - ../../src/snake_trex/evaluation/ranking.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_switch_training.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/halfcheetah/ranking/switch_training.json:
        cache: false
  policy_switch_training_halfcheetah:
    matrix: &id006
      approach: *id005
      agent:
      - 0
      - 1
      - 2
    cmd: repro train-policy --params params/halfcheetah_switch_training.yaml --approach ${item.approach}
      --agent ${item.agent} --reward-dir models/halfcheetah/switch_training/reward --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz
      --out models/halfcheetah/switch_training/policy --no-progress
    deps:
    - models/halfcheetah/switch_training/reward/${item.approach}_${item.agent}.pt
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_envs.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/rl.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/curriculum.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/model.py
    - ../../src/snake_trex/envs/rewards.py
    - ../../src/snake_trex/envs/snake.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/envs/tasks.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/noise_ranking.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/relabel.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/training.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/learned_reward.py
    - ../../src/snake_trex/rl/policy.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/relabel.py
    - ../../src/snake_trex/rl/reward_wrapper.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_switch_training.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/halfcheetah/switch_training/policy/${item.approach}_${item.agent}
  evaluate_switch_training_halfcheetah:
    matrix: *id006
    cmd: repro evaluate-policy --params params/halfcheetah_switch_training.yaml --policy models/halfcheetah/switch_training/policy/${item.approach}_${item.agent}
      --out results/halfcheetah/metrics/switch_training/${item.approach}_${item.agent}.json --curve results/halfcheetah/curves/switch_training/${item.approach}_${item.agent}.tsv
    deps:
    - models/halfcheetah/switch_training/policy/${item.approach}_${item.agent}
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_envs.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/rl.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/curriculum.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/model.py
    - ../../src/snake_trex/envs/rewards.py
    - ../../src/snake_trex/envs/snake.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/envs/tasks.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/learned_reward.py
    - ../../src/snake_trex/rl/policy.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/reward_wrapper.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_switch_training.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/switch_training/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/switch_training/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_switch_wrapper_halfcheetah:
    matrix:
      approach: &id007
      - pair
      seed:
      - 0
      - 1
      - 2
    cmd: repro train-reward --params params/halfcheetah_switch_wrapper.yaml --approach ${item.approach}
      --seed ${item.seed} --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz --out
      models/halfcheetah/switch_wrapper/reward/${item.approach}_${item.seed}.pt --metrics results/halfcheetah/reward/switch_wrapper/${item.approach}_${item.seed}.json
      --no-progress
    deps:
    - ../../calibration/data/halfcheetah/demonstrations.npz
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/reward.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/noise_ranking.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/training.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_switch_wrapper.yaml:
      - data
      - reward_net
    outs:
    - models/halfcheetah/switch_wrapper/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/halfcheetah/reward/switch_wrapper/${item.approach}_${item.seed}.json:
        cache: false
  ranking_switch_wrapper_halfcheetah:
    cmd: repro evaluate-ranking --params params/halfcheetah_switch_wrapper.yaml --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz
      --reward-dir models/halfcheetah/switch_wrapper/reward --out results/halfcheetah/ranking/switch_wrapper.json
    deps:
    - ../../calibration/data/halfcheetah/demonstrations.npz
    - models/halfcheetah/switch_wrapper/reward
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/reward.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/evaluation/__init__.py
    - ../../src/snake_trex/evaluation/metrics.py
    - ../../src/snake_trex/evaluation/ranking.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_switch_wrapper.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/halfcheetah/ranking/switch_wrapper.json:
        cache: false
  policy_switch_wrapper_halfcheetah:
    matrix: &id008
      approach: *id007
      agent:
      - 0
      - 1
      - 2
    cmd: repro train-policy --params params/halfcheetah_switch_wrapper.yaml --approach ${item.approach}
      --agent ${item.agent} --reward-dir models/halfcheetah/switch_wrapper/reward --demonstrations ../../calibration/data/halfcheetah/demonstrations.npz
      --out models/halfcheetah/switch_wrapper/policy --no-progress
    deps:
    - models/halfcheetah/switch_wrapper/reward
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_envs.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/rl.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/curriculum.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/model.py
    - ../../src/snake_trex/envs/rewards.py
    - ../../src/snake_trex/envs/snake.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/envs/tasks.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/noise_ranking.py
    - ../../src/snake_trex/preference/prefnet.py
    - ../../src/snake_trex/preference/relabel.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/training.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/learned_reward.py
    - ../../src/snake_trex/rl/policy.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/relabel.py
    - ../../src/snake_trex/rl/reward_wrapper.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_switch_wrapper.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/halfcheetah/switch_wrapper/policy/${item.approach}_${item.agent}
  evaluate_switch_wrapper_halfcheetah:
    matrix: *id008
    cmd: repro evaluate-policy --params params/halfcheetah_switch_wrapper.yaml --policy models/halfcheetah/switch_wrapper/policy/${item.approach}_${item.agent}
      --out results/halfcheetah/metrics/switch_wrapper/${item.approach}_${item.agent}.json --curve results/halfcheetah/curves/switch_wrapper/${item.approach}_${item.agent}.tsv
    deps:
    - models/halfcheetah/switch_wrapper/policy/${item.approach}_${item.agent}
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_envs.py
    - ../../src/snake_trex/commands/_metrics.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/rl.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/curriculum.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/model.py
    - ../../src/snake_trex/envs/rewards.py
    - ../../src/snake_trex/envs/snake.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/envs/tasks.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/pipeline/__init__.py
    - ../../src/snake_trex/pipeline/provenance.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/learned_reward.py
    - ../../src/snake_trex/rl/policy.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/reward_wrapper.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_switch_wrapper.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/switch_wrapper/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/switch_wrapper/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  report_halfcheetah:
    cmd: repro calibration-report --results results --task halfcheetah --params ../../calibration/params/halfcheetah_thesis.yaml
      --setting switch_labels=params/halfcheetah_switch_labels.yaml --setting switch_loss=params/halfcheetah_switch_loss.yaml
      --setting switch_training=params/halfcheetah_switch_training.yaml --setting switch_wrapper=params/halfcheetah_switch_wrapper.yaml
      --references ../../calibration/results/halfcheetah --out-dir results/halfcheetah
    deps:
    - results/halfcheetah/metrics
    - results/halfcheetah/curves
    - results/halfcheetah/ranking
    - ../../calibration/results/halfcheetah/metrics/demonstrations.json
    - ../../calibration/results/halfcheetah/metrics/control
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/calibration.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/evaluation/__init__.py
    - ../../src/snake_trex/evaluation/intervals.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/approaches.py
    - ../../src/snake_trex/preference/labels.py
    - ../../src/snake_trex/preference/losses.py
    - ../../src/snake_trex/preference/reward_inputs.py
    - ../../src/snake_trex/preference/subtrajectories.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/registry.py
    - ../../src/snake_trex/report/__init__.py
    - ../../src/snake_trex/report/calibration.py
    - ../../src/snake_trex/report/calibration_files.py
    - ../../src/snake_trex/report/calibration_question.py
    - ../../src/snake_trex/report/calibration_question_render.py
    - ../../src/snake_trex/report/calibration_render.py
    - ../../src/snake_trex/report/calibration_summary.py
    - ../../src/snake_trex/report/markdown.py
    - ../../src/snake_trex/report/profile_figure.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - ../../calibration/params/halfcheetah_thesis.yaml:
      - data
      - statistics
      - policy.table_protocol
    - params/halfcheetah_switch_labels.yaml: null
    - params/halfcheetah_switch_loss.yaml: null
    - params/halfcheetah_switch_training.yaml: null
    - params/halfcheetah_switch_wrapper.yaml: null
    outs:
    - results/halfcheetah/agents.csv:
        cache: false
    - results/halfcheetah/agents.png:
        cache: false
    - results/halfcheetah/profiles.png:
        cache: false
    - results/halfcheetah/section.md:
        cache: false
    metrics:
    - results/halfcheetah/summary.json:
        cache: false
