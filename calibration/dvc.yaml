# The calibration pipeline (issue 19, docs/calibration.md): the thesis' chain on
# Gymnasium's HalfCheetah-v5 and Hopper-v5, where T-REX is known to beat its
# demonstrations, and on Swimmer-v5, the snake-like task (issue 28), with T-REX's recipe
# (trex) beside the thesis' set-up (thesis) on the same demonstrations, and (HalfCheetah,
# Hopper) T-REX's recipe with triplets and the thesis' timestep labels (trex_triplet,
# trex_timestep_pair, trex_timestep_triplet; issue 27). Run with
# `make calibrate`, not by `make repro`.
# Written by calibration/generate.py: edit that, not this file. Paths are relative to
# this directory. Source deps: every file a stage's `repro` command can reach
# (tests/test_dvc_deps.py checks this file too, and that the generator writes it so).
# Large artifacts (data/, models/) are DVC-cached; results/ is committed to git.
stages:
  demonstrate_halfcheetah:
    cmd: repro demonstrate --params params/halfcheetah_thesis.yaml --out data/halfcheetah/checkpoints
      --no-progress
    deps:
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/demonstrator.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_thesis.yaml:
      - env
      - demonstrator
    outs:
    - data/halfcheetah/checkpoints
  rollout_halfcheetah:
    cmd: repro rollout --params params/halfcheetah_thesis.yaml --checkpoints data/halfcheetah/checkpoints
      --out data/halfcheetah/demonstrations.npz --summary results/halfcheetah/metrics/demonstrations.json
      --curve results/halfcheetah/curves/demonstrator.tsv --no-progress
    deps:
    - data/halfcheetah/checkpoints
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_thesis.yaml:
      - env
      - rollout
    outs:
    - data/halfcheetah/demonstrations.npz
    metrics:
    - results/halfcheetah/metrics/demonstrations.json:
        cache: false
    plots:
    - results/halfcheetah/curves/demonstrator.tsv:
        cache: false
  reward_net_trex_halfcheetah:
    matrix:
      approach:
      - trex_pair
      seed:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-reward --params params/halfcheetah_trex.yaml --approach ${item.approach} --seed ${item.seed}
      --demonstrations data/halfcheetah/demonstrations.npz --out models/halfcheetah/trex/reward/${item.approach}_${item.seed}.pt
      --metrics results/halfcheetah/reward/trex/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/halfcheetah/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_trex.yaml:
      - data
      - reward_net
    outs:
    - models/halfcheetah/trex/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/halfcheetah/reward/trex/${item.approach}_${item.seed}.json:
        cache: false
  ranking_trex_halfcheetah:
    cmd: repro evaluate-ranking --params params/halfcheetah_trex.yaml --demonstrations data/halfcheetah/demonstrations.npz
      --reward-dir models/halfcheetah/trex/reward --out results/halfcheetah/ranking/trex.json
    deps:
    - data/halfcheetah/demonstrations.npz
    - models/halfcheetah/trex/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_trex.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/halfcheetah/ranking/trex.json:
        cache: false
  policy_trex_halfcheetah:
    matrix: &id001
      approach:
      - trex_pair
      agent:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-policy --params params/halfcheetah_trex.yaml --approach ${item.approach} --agent
      ${item.agent} --reward-dir models/halfcheetah/trex/reward --demonstrations data/halfcheetah/demonstrations.npz
      --out models/halfcheetah/trex/policy --no-progress
    deps:
    - models/halfcheetah/trex/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_trex.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/halfcheetah/trex/policy/${item.approach}_${item.agent}
  evaluate_trex_halfcheetah:
    matrix: *id001
    cmd: repro evaluate-policy --params params/halfcheetah_trex.yaml --policy models/halfcheetah/trex/policy/${item.approach}_${item.agent}
      --out results/halfcheetah/metrics/trex/${item.approach}_${item.agent}.json --curve results/halfcheetah/curves/trex/${item.approach}_${item.agent}.tsv
    deps:
    - models/halfcheetah/trex/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_trex.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/trex/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/trex/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_thesis_halfcheetah:
    matrix:
      approach: &id002
      - pair
      - naive_triplet
      seed:
      - 0
      - 1
      - 2
    cmd: repro train-reward --params params/halfcheetah_thesis.yaml --approach ${item.approach} --seed
      ${item.seed} --demonstrations data/halfcheetah/demonstrations.npz --out models/halfcheetah/thesis/reward/${item.approach}_${item.seed}.pt
      --metrics results/halfcheetah/reward/thesis/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/halfcheetah/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_thesis.yaml:
      - data
      - reward_net
    outs:
    - models/halfcheetah/thesis/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/halfcheetah/reward/thesis/${item.approach}_${item.seed}.json:
        cache: false
  ranking_thesis_halfcheetah:
    cmd: repro evaluate-ranking --params params/halfcheetah_thesis.yaml --demonstrations data/halfcheetah/demonstrations.npz
      --reward-dir models/halfcheetah/thesis/reward --out results/halfcheetah/ranking/thesis.json
    deps:
    - data/halfcheetah/demonstrations.npz
    - models/halfcheetah/thesis/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_thesis.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/halfcheetah/ranking/thesis.json:
        cache: false
  policy_thesis_halfcheetah:
    matrix: &id003
      approach: *id002
      agent:
      - 0
      - 1
      - 2
    cmd: repro train-policy --params params/halfcheetah_thesis.yaml --approach ${item.approach} --agent
      ${item.agent} --reward-dir models/halfcheetah/thesis/reward --demonstrations data/halfcheetah/demonstrations.npz
      --out models/halfcheetah/thesis/policy --no-progress
    deps:
    - models/halfcheetah/thesis/reward/${item.approach}_${item.agent}.pt
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_thesis.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/halfcheetah/thesis/policy/${item.approach}_${item.agent}
  evaluate_thesis_halfcheetah:
    matrix: *id003
    cmd: repro evaluate-policy --params params/halfcheetah_thesis.yaml --policy models/halfcheetah/thesis/policy/${item.approach}_${item.agent}
      --out results/halfcheetah/metrics/thesis/${item.approach}_${item.agent}.json --curve results/halfcheetah/curves/thesis/${item.approach}_${item.agent}.tsv
    deps:
    - models/halfcheetah/thesis/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_thesis.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/thesis/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/thesis/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_trex_triplet_halfcheetah:
    matrix:
      approach:
      - trex_triplet
      seed:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-reward --params params/halfcheetah_trex_triplet.yaml --approach ${item.approach}
      --seed ${item.seed} --demonstrations data/halfcheetah/demonstrations.npz --out models/halfcheetah/trex_triplet/reward/${item.approach}_${item.seed}.pt
      --metrics results/halfcheetah/reward/trex_triplet/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/halfcheetah/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_trex_triplet.yaml:
      - data
      - reward_net
    outs:
    - models/halfcheetah/trex_triplet/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/halfcheetah/reward/trex_triplet/${item.approach}_${item.seed}.json:
        cache: false
  ranking_trex_triplet_halfcheetah:
    cmd: repro evaluate-ranking --params params/halfcheetah_trex_triplet.yaml --demonstrations data/halfcheetah/demonstrations.npz
      --reward-dir models/halfcheetah/trex_triplet/reward --out results/halfcheetah/ranking/trex_triplet.json
    deps:
    - data/halfcheetah/demonstrations.npz
    - models/halfcheetah/trex_triplet/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_trex_triplet.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/halfcheetah/ranking/trex_triplet.json:
        cache: false
  policy_trex_triplet_halfcheetah:
    matrix: &id004
      approach:
      - trex_triplet
      agent:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-policy --params params/halfcheetah_trex_triplet.yaml --approach ${item.approach}
      --agent ${item.agent} --reward-dir models/halfcheetah/trex_triplet/reward --demonstrations data/halfcheetah/demonstrations.npz
      --out models/halfcheetah/trex_triplet/policy --no-progress
    deps:
    - models/halfcheetah/trex_triplet/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_trex_triplet.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/halfcheetah/trex_triplet/policy/${item.approach}_${item.agent}
  evaluate_trex_triplet_halfcheetah:
    matrix: *id004
    cmd: repro evaluate-policy --params params/halfcheetah_trex_triplet.yaml --policy models/halfcheetah/trex_triplet/policy/${item.approach}_${item.agent}
      --out results/halfcheetah/metrics/trex_triplet/${item.approach}_${item.agent}.json --curve results/halfcheetah/curves/trex_triplet/${item.approach}_${item.agent}.tsv
    deps:
    - models/halfcheetah/trex_triplet/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_trex_triplet.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/trex_triplet/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/trex_triplet/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_trex_timestep_pair_halfcheetah:
    matrix:
      approach:
      - pair
      seed:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-reward --params params/halfcheetah_trex_timestep_pair.yaml --approach ${item.approach}
      --seed ${item.seed} --demonstrations data/halfcheetah/demonstrations.npz --out models/halfcheetah/trex_timestep_pair/reward/${item.approach}_${item.seed}.pt
      --metrics results/halfcheetah/reward/trex_timestep_pair/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/halfcheetah/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_trex_timestep_pair.yaml:
      - data
      - reward_net
    outs:
    - models/halfcheetah/trex_timestep_pair/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/halfcheetah/reward/trex_timestep_pair/${item.approach}_${item.seed}.json:
        cache: false
  ranking_trex_timestep_pair_halfcheetah:
    cmd: repro evaluate-ranking --params params/halfcheetah_trex_timestep_pair.yaml --demonstrations data/halfcheetah/demonstrations.npz
      --reward-dir models/halfcheetah/trex_timestep_pair/reward --out results/halfcheetah/ranking/trex_timestep_pair.json
    deps:
    - data/halfcheetah/demonstrations.npz
    - models/halfcheetah/trex_timestep_pair/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_trex_timestep_pair.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/halfcheetah/ranking/trex_timestep_pair.json:
        cache: false
  policy_trex_timestep_pair_halfcheetah:
    matrix: &id005
      approach:
      - pair
      agent:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-policy --params params/halfcheetah_trex_timestep_pair.yaml --approach ${item.approach}
      --agent ${item.agent} --reward-dir models/halfcheetah/trex_timestep_pair/reward --demonstrations
      data/halfcheetah/demonstrations.npz --out models/halfcheetah/trex_timestep_pair/policy --no-progress
    deps:
    - models/halfcheetah/trex_timestep_pair/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_trex_timestep_pair.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/halfcheetah/trex_timestep_pair/policy/${item.approach}_${item.agent}
  evaluate_trex_timestep_pair_halfcheetah:
    matrix: *id005
    cmd: repro evaluate-policy --params params/halfcheetah_trex_timestep_pair.yaml --policy models/halfcheetah/trex_timestep_pair/policy/${item.approach}_${item.agent}
      --out results/halfcheetah/metrics/trex_timestep_pair/${item.approach}_${item.agent}.json --curve
      results/halfcheetah/curves/trex_timestep_pair/${item.approach}_${item.agent}.tsv
    deps:
    - models/halfcheetah/trex_timestep_pair/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_trex_timestep_pair.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/trex_timestep_pair/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/trex_timestep_pair/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_trex_timestep_triplet_halfcheetah:
    matrix:
      approach:
      - triplet
      - naive_triplet
      seed:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-reward --params params/halfcheetah_trex_timestep_triplet.yaml --approach ${item.approach}
      --seed ${item.seed} --demonstrations data/halfcheetah/demonstrations.npz --out models/halfcheetah/trex_timestep_triplet/reward/${item.approach}_${item.seed}.pt
      --metrics results/halfcheetah/reward/trex_timestep_triplet/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/halfcheetah/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_trex_timestep_triplet.yaml:
      - data
      - reward_net
    outs:
    - models/halfcheetah/trex_timestep_triplet/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/halfcheetah/reward/trex_timestep_triplet/${item.approach}_${item.seed}.json:
        cache: false
  ranking_trex_timestep_triplet_halfcheetah:
    cmd: repro evaluate-ranking --params params/halfcheetah_trex_timestep_triplet.yaml --demonstrations
      data/halfcheetah/demonstrations.npz --reward-dir models/halfcheetah/trex_timestep_triplet/reward
      --out results/halfcheetah/ranking/trex_timestep_triplet.json
    deps:
    - data/halfcheetah/demonstrations.npz
    - models/halfcheetah/trex_timestep_triplet/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_trex_timestep_triplet.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/halfcheetah/ranking/trex_timestep_triplet.json:
        cache: false
  policy_trex_timestep_triplet_halfcheetah:
    matrix: &id006
      approach:
      - triplet
      - naive_triplet
      agent:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-policy --params params/halfcheetah_trex_timestep_triplet.yaml --approach ${item.approach}
      --agent ${item.agent} --reward-dir models/halfcheetah/trex_timestep_triplet/reward --demonstrations
      data/halfcheetah/demonstrations.npz --out models/halfcheetah/trex_timestep_triplet/policy --no-progress
    deps:
    - models/halfcheetah/trex_timestep_triplet/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_trex_timestep_triplet.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/halfcheetah/trex_timestep_triplet/policy/${item.approach}_${item.agent}
  evaluate_trex_timestep_triplet_halfcheetah:
    matrix: *id006
    cmd: repro evaluate-policy --params params/halfcheetah_trex_timestep_triplet.yaml --policy models/halfcheetah/trex_timestep_triplet/policy/${item.approach}_${item.agent}
      --out results/halfcheetah/metrics/trex_timestep_triplet/${item.approach}_${item.agent}.json --curve
      results/halfcheetah/curves/trex_timestep_triplet/${item.approach}_${item.agent}.tsv
    deps:
    - models/halfcheetah/trex_timestep_triplet/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_trex_timestep_triplet.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/trex_timestep_triplet/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/trex_timestep_triplet/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  control_halfcheetah:
    matrix:
      kind:
      - untrained
      - ground_truth
    cmd: repro train-control --params params/halfcheetah_thesis.yaml --kind ${item.kind} --out models/halfcheetah/control
      --no-progress
    deps:
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_thesis.yaml:
      - env
      - rollout
      - policy
      - controls
    outs:
    - models/halfcheetah/control/${item.kind}
  evaluate_control_halfcheetah:
    matrix:
      kind:
      - untrained
      - ground_truth
    cmd: repro evaluate-policy --params params/halfcheetah_thesis.yaml --policy models/halfcheetah/control/${item.kind}
      --out results/halfcheetah/metrics/control/${item.kind}.json --curve results/halfcheetah/curves/control/${item.kind}.tsv
    deps:
    - models/halfcheetah/control/${item.kind}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/halfcheetah_thesis.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/halfcheetah/metrics/control/${item.kind}.json:
        cache: false
    plots:
    - results/halfcheetah/curves/control/${item.kind}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  report_halfcheetah:
    cmd: repro calibration-report --results results --task halfcheetah --params params/halfcheetah_thesis.yaml
      --setting trex=params/halfcheetah_trex.yaml --setting thesis=params/halfcheetah_thesis.yaml --setting
      trex_triplet=params/halfcheetah_trex_triplet.yaml --setting trex_timestep_pair=params/halfcheetah_trex_timestep_pair.yaml
      --setting trex_timestep_triplet=params/halfcheetah_trex_timestep_triplet.yaml --out-dir results/halfcheetah
    deps:
    - results/halfcheetah/metrics
    - results/halfcheetah/curves
    - results/halfcheetah/ranking
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/calibration.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/intervals.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/report/__init__.py
    - ../src/snake_trex/report/calibration.py
    - ../src/snake_trex/report/calibration_files.py
    - ../src/snake_trex/report/calibration_question.py
    - ../src/snake_trex/report/calibration_question_render.py
    - ../src/snake_trex/report/calibration_render.py
    - ../src/snake_trex/report/calibration_summary.py
    - ../src/snake_trex/report/markdown.py
    - ../src/snake_trex/report/profile_figure.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/halfcheetah_trex.yaml: null
    - params/halfcheetah_thesis.yaml: null
    - params/halfcheetah_trex_triplet.yaml: null
    - params/halfcheetah_trex_timestep_pair.yaml: null
    - params/halfcheetah_trex_timestep_triplet.yaml: null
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
  demonstrate_hopper:
    cmd: repro demonstrate --params params/hopper_thesis.yaml --out data/hopper/checkpoints --no-progress
    deps:
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/demonstrator.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_thesis.yaml:
      - env
      - demonstrator
    outs:
    - data/hopper/checkpoints
  rollout_hopper:
    cmd: repro rollout --params params/hopper_thesis.yaml --checkpoints data/hopper/checkpoints --out
      data/hopper/demonstrations.npz --summary results/hopper/metrics/demonstrations.json --curve results/hopper/curves/demonstrator.tsv
      --no-progress
    deps:
    - data/hopper/checkpoints
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_thesis.yaml:
      - env
      - rollout
    outs:
    - data/hopper/demonstrations.npz
    metrics:
    - results/hopper/metrics/demonstrations.json:
        cache: false
    plots:
    - results/hopper/curves/demonstrator.tsv:
        cache: false
  reward_net_trex_hopper:
    matrix:
      approach:
      - trex_pair
      seed:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-reward --params params/hopper_trex.yaml --approach ${item.approach} --seed ${item.seed}
      --demonstrations data/hopper/demonstrations.npz --out models/hopper/trex/reward/${item.approach}_${item.seed}.pt
      --metrics results/hopper/reward/trex/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/hopper/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_trex.yaml:
      - data
      - reward_net
    outs:
    - models/hopper/trex/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/hopper/reward/trex/${item.approach}_${item.seed}.json:
        cache: false
  ranking_trex_hopper:
    cmd: repro evaluate-ranking --params params/hopper_trex.yaml --demonstrations data/hopper/demonstrations.npz
      --reward-dir models/hopper/trex/reward --out results/hopper/ranking/trex.json
    deps:
    - data/hopper/demonstrations.npz
    - models/hopper/trex/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_trex.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/hopper/ranking/trex.json:
        cache: false
  policy_trex_hopper:
    matrix: &id007
      approach:
      - trex_pair
      agent:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-policy --params params/hopper_trex.yaml --approach ${item.approach} --agent ${item.agent}
      --reward-dir models/hopper/trex/reward --demonstrations data/hopper/demonstrations.npz --out models/hopper/trex/policy
      --no-progress
    deps:
    - models/hopper/trex/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_trex.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/hopper/trex/policy/${item.approach}_${item.agent}
  evaluate_trex_hopper:
    matrix: *id007
    cmd: repro evaluate-policy --params params/hopper_trex.yaml --policy models/hopper/trex/policy/${item.approach}_${item.agent}
      --out results/hopper/metrics/trex/${item.approach}_${item.agent}.json --curve results/hopper/curves/trex/${item.approach}_${item.agent}.tsv
    deps:
    - models/hopper/trex/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_trex.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/hopper/metrics/trex/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/hopper/curves/trex/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_thesis_hopper:
    matrix:
      approach: &id008
      - pair
      - naive_triplet
      seed:
      - 0
      - 1
      - 2
    cmd: repro train-reward --params params/hopper_thesis.yaml --approach ${item.approach} --seed ${item.seed}
      --demonstrations data/hopper/demonstrations.npz --out models/hopper/thesis/reward/${item.approach}_${item.seed}.pt
      --metrics results/hopper/reward/thesis/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/hopper/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_thesis.yaml:
      - data
      - reward_net
    outs:
    - models/hopper/thesis/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/hopper/reward/thesis/${item.approach}_${item.seed}.json:
        cache: false
  ranking_thesis_hopper:
    cmd: repro evaluate-ranking --params params/hopper_thesis.yaml --demonstrations data/hopper/demonstrations.npz
      --reward-dir models/hopper/thesis/reward --out results/hopper/ranking/thesis.json
    deps:
    - data/hopper/demonstrations.npz
    - models/hopper/thesis/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_thesis.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/hopper/ranking/thesis.json:
        cache: false
  policy_thesis_hopper:
    matrix: &id009
      approach: *id008
      agent:
      - 0
      - 1
      - 2
    cmd: repro train-policy --params params/hopper_thesis.yaml --approach ${item.approach} --agent ${item.agent}
      --reward-dir models/hopper/thesis/reward --demonstrations data/hopper/demonstrations.npz --out models/hopper/thesis/policy
      --no-progress
    deps:
    - models/hopper/thesis/reward/${item.approach}_${item.agent}.pt
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_thesis.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/hopper/thesis/policy/${item.approach}_${item.agent}
  evaluate_thesis_hopper:
    matrix: *id009
    cmd: repro evaluate-policy --params params/hopper_thesis.yaml --policy models/hopper/thesis/policy/${item.approach}_${item.agent}
      --out results/hopper/metrics/thesis/${item.approach}_${item.agent}.json --curve results/hopper/curves/thesis/${item.approach}_${item.agent}.tsv
    deps:
    - models/hopper/thesis/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_thesis.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/hopper/metrics/thesis/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/hopper/curves/thesis/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_trex_triplet_hopper:
    matrix:
      approach:
      - trex_triplet
      seed:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-reward --params params/hopper_trex_triplet.yaml --approach ${item.approach} --seed
      ${item.seed} --demonstrations data/hopper/demonstrations.npz --out models/hopper/trex_triplet/reward/${item.approach}_${item.seed}.pt
      --metrics results/hopper/reward/trex_triplet/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/hopper/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_trex_triplet.yaml:
      - data
      - reward_net
    outs:
    - models/hopper/trex_triplet/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/hopper/reward/trex_triplet/${item.approach}_${item.seed}.json:
        cache: false
  ranking_trex_triplet_hopper:
    cmd: repro evaluate-ranking --params params/hopper_trex_triplet.yaml --demonstrations data/hopper/demonstrations.npz
      --reward-dir models/hopper/trex_triplet/reward --out results/hopper/ranking/trex_triplet.json
    deps:
    - data/hopper/demonstrations.npz
    - models/hopper/trex_triplet/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_trex_triplet.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/hopper/ranking/trex_triplet.json:
        cache: false
  policy_trex_triplet_hopper:
    matrix: &id010
      approach:
      - trex_triplet
      agent:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-policy --params params/hopper_trex_triplet.yaml --approach ${item.approach} --agent
      ${item.agent} --reward-dir models/hopper/trex_triplet/reward --demonstrations data/hopper/demonstrations.npz
      --out models/hopper/trex_triplet/policy --no-progress
    deps:
    - models/hopper/trex_triplet/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_trex_triplet.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/hopper/trex_triplet/policy/${item.approach}_${item.agent}
  evaluate_trex_triplet_hopper:
    matrix: *id010
    cmd: repro evaluate-policy --params params/hopper_trex_triplet.yaml --policy models/hopper/trex_triplet/policy/${item.approach}_${item.agent}
      --out results/hopper/metrics/trex_triplet/${item.approach}_${item.agent}.json --curve results/hopper/curves/trex_triplet/${item.approach}_${item.agent}.tsv
    deps:
    - models/hopper/trex_triplet/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_trex_triplet.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/hopper/metrics/trex_triplet/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/hopper/curves/trex_triplet/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_trex_timestep_pair_hopper:
    matrix:
      approach:
      - pair
      seed:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-reward --params params/hopper_trex_timestep_pair.yaml --approach ${item.approach}
      --seed ${item.seed} --demonstrations data/hopper/demonstrations.npz --out models/hopper/trex_timestep_pair/reward/${item.approach}_${item.seed}.pt
      --metrics results/hopper/reward/trex_timestep_pair/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/hopper/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_trex_timestep_pair.yaml:
      - data
      - reward_net
    outs:
    - models/hopper/trex_timestep_pair/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/hopper/reward/trex_timestep_pair/${item.approach}_${item.seed}.json:
        cache: false
  ranking_trex_timestep_pair_hopper:
    cmd: repro evaluate-ranking --params params/hopper_trex_timestep_pair.yaml --demonstrations data/hopper/demonstrations.npz
      --reward-dir models/hopper/trex_timestep_pair/reward --out results/hopper/ranking/trex_timestep_pair.json
    deps:
    - data/hopper/demonstrations.npz
    - models/hopper/trex_timestep_pair/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_trex_timestep_pair.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/hopper/ranking/trex_timestep_pair.json:
        cache: false
  policy_trex_timestep_pair_hopper:
    matrix: &id011
      approach:
      - pair
      agent:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-policy --params params/hopper_trex_timestep_pair.yaml --approach ${item.approach}
      --agent ${item.agent} --reward-dir models/hopper/trex_timestep_pair/reward --demonstrations data/hopper/demonstrations.npz
      --out models/hopper/trex_timestep_pair/policy --no-progress
    deps:
    - models/hopper/trex_timestep_pair/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_trex_timestep_pair.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/hopper/trex_timestep_pair/policy/${item.approach}_${item.agent}
  evaluate_trex_timestep_pair_hopper:
    matrix: *id011
    cmd: repro evaluate-policy --params params/hopper_trex_timestep_pair.yaml --policy models/hopper/trex_timestep_pair/policy/${item.approach}_${item.agent}
      --out results/hopper/metrics/trex_timestep_pair/${item.approach}_${item.agent}.json --curve results/hopper/curves/trex_timestep_pair/${item.approach}_${item.agent}.tsv
    deps:
    - models/hopper/trex_timestep_pair/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_trex_timestep_pair.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/hopper/metrics/trex_timestep_pair/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/hopper/curves/trex_timestep_pair/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_trex_timestep_triplet_hopper:
    matrix:
      approach:
      - triplet
      - naive_triplet
      seed:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-reward --params params/hopper_trex_timestep_triplet.yaml --approach ${item.approach}
      --seed ${item.seed} --demonstrations data/hopper/demonstrations.npz --out models/hopper/trex_timestep_triplet/reward/${item.approach}_${item.seed}.pt
      --metrics results/hopper/reward/trex_timestep_triplet/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/hopper/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_trex_timestep_triplet.yaml:
      - data
      - reward_net
    outs:
    - models/hopper/trex_timestep_triplet/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/hopper/reward/trex_timestep_triplet/${item.approach}_${item.seed}.json:
        cache: false
  ranking_trex_timestep_triplet_hopper:
    cmd: repro evaluate-ranking --params params/hopper_trex_timestep_triplet.yaml --demonstrations data/hopper/demonstrations.npz
      --reward-dir models/hopper/trex_timestep_triplet/reward --out results/hopper/ranking/trex_timestep_triplet.json
    deps:
    - data/hopper/demonstrations.npz
    - models/hopper/trex_timestep_triplet/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_trex_timestep_triplet.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/hopper/ranking/trex_timestep_triplet.json:
        cache: false
  policy_trex_timestep_triplet_hopper:
    matrix: &id012
      approach:
      - triplet
      - naive_triplet
      agent:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-policy --params params/hopper_trex_timestep_triplet.yaml --approach ${item.approach}
      --agent ${item.agent} --reward-dir models/hopper/trex_timestep_triplet/reward --demonstrations data/hopper/demonstrations.npz
      --out models/hopper/trex_timestep_triplet/policy --no-progress
    deps:
    - models/hopper/trex_timestep_triplet/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_trex_timestep_triplet.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/hopper/trex_timestep_triplet/policy/${item.approach}_${item.agent}
  evaluate_trex_timestep_triplet_hopper:
    matrix: *id012
    cmd: repro evaluate-policy --params params/hopper_trex_timestep_triplet.yaml --policy models/hopper/trex_timestep_triplet/policy/${item.approach}_${item.agent}
      --out results/hopper/metrics/trex_timestep_triplet/${item.approach}_${item.agent}.json --curve results/hopper/curves/trex_timestep_triplet/${item.approach}_${item.agent}.tsv
    deps:
    - models/hopper/trex_timestep_triplet/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_trex_timestep_triplet.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/hopper/metrics/trex_timestep_triplet/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/hopper/curves/trex_timestep_triplet/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  control_hopper:
    matrix:
      kind:
      - untrained
      - ground_truth
    cmd: repro train-control --params params/hopper_thesis.yaml --kind ${item.kind} --out models/hopper/control
      --no-progress
    deps:
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_thesis.yaml:
      - env
      - rollout
      - policy
      - controls
    outs:
    - models/hopper/control/${item.kind}
  evaluate_control_hopper:
    matrix:
      kind:
      - untrained
      - ground_truth
    cmd: repro evaluate-policy --params params/hopper_thesis.yaml --policy models/hopper/control/${item.kind}
      --out results/hopper/metrics/control/${item.kind}.json --curve results/hopper/curves/control/${item.kind}.tsv
    deps:
    - models/hopper/control/${item.kind}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/hopper_thesis.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/hopper/metrics/control/${item.kind}.json:
        cache: false
    plots:
    - results/hopper/curves/control/${item.kind}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  report_hopper:
    cmd: repro calibration-report --results results --task hopper --params params/hopper_thesis.yaml --setting
      trex=params/hopper_trex.yaml --setting thesis=params/hopper_thesis.yaml --setting trex_triplet=params/hopper_trex_triplet.yaml
      --setting trex_timestep_pair=params/hopper_trex_timestep_pair.yaml --setting trex_timestep_triplet=params/hopper_trex_timestep_triplet.yaml
      --out-dir results/hopper
    deps:
    - results/hopper/metrics
    - results/hopper/curves
    - results/hopper/ranking
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/calibration.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/intervals.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/report/__init__.py
    - ../src/snake_trex/report/calibration.py
    - ../src/snake_trex/report/calibration_files.py
    - ../src/snake_trex/report/calibration_question.py
    - ../src/snake_trex/report/calibration_question_render.py
    - ../src/snake_trex/report/calibration_render.py
    - ../src/snake_trex/report/calibration_summary.py
    - ../src/snake_trex/report/markdown.py
    - ../src/snake_trex/report/profile_figure.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/hopper_trex.yaml: null
    - params/hopper_thesis.yaml: null
    - params/hopper_trex_triplet.yaml: null
    - params/hopper_trex_timestep_pair.yaml: null
    - params/hopper_trex_timestep_triplet.yaml: null
    outs:
    - results/hopper/agents.csv:
        cache: false
    - results/hopper/agents.png:
        cache: false
    - results/hopper/profiles.png:
        cache: false
    - results/hopper/section.md:
        cache: false
    metrics:
    - results/hopper/summary.json:
        cache: false
  demonstrate_swimmer:
    cmd: repro demonstrate --params params/swimmer_thesis.yaml --out data/swimmer/checkpoints --no-progress
    deps:
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/demonstrator.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/swimmer_thesis.yaml:
      - env
      - demonstrator
    outs:
    - data/swimmer/checkpoints
  rollout_swimmer:
    cmd: repro rollout --params params/swimmer_thesis.yaml --checkpoints data/swimmer/checkpoints --out
      data/swimmer/demonstrations.npz --summary results/swimmer/metrics/demonstrations.json --curve results/swimmer/curves/demonstrator.tsv
      --no-progress
    deps:
    - data/swimmer/checkpoints
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/swimmer_thesis.yaml:
      - env
      - rollout
    outs:
    - data/swimmer/demonstrations.npz
    metrics:
    - results/swimmer/metrics/demonstrations.json:
        cache: false
    plots:
    - results/swimmer/curves/demonstrator.tsv:
        cache: false
  reward_net_trex_swimmer:
    matrix:
      approach:
      - trex_pair
      seed:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-reward --params params/swimmer_trex.yaml --approach ${item.approach} --seed ${item.seed}
      --demonstrations data/swimmer/demonstrations.npz --out models/swimmer/trex/reward/${item.approach}_${item.seed}.pt
      --metrics results/swimmer/reward/trex/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/swimmer/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/swimmer_trex.yaml:
      - data
      - reward_net
    outs:
    - models/swimmer/trex/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/swimmer/reward/trex/${item.approach}_${item.seed}.json:
        cache: false
  ranking_trex_swimmer:
    cmd: repro evaluate-ranking --params params/swimmer_trex.yaml --demonstrations data/swimmer/demonstrations.npz
      --reward-dir models/swimmer/trex/reward --out results/swimmer/ranking/trex.json
    deps:
    - data/swimmer/demonstrations.npz
    - models/swimmer/trex/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/swimmer_trex.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/swimmer/ranking/trex.json:
        cache: false
  policy_trex_swimmer:
    matrix: &id013
      approach:
      - trex_pair
      agent:
      - 0
      - 1
      - 2
      - 3
      - 4
    cmd: repro train-policy --params params/swimmer_trex.yaml --approach ${item.approach} --agent ${item.agent}
      --reward-dir models/swimmer/trex/reward --demonstrations data/swimmer/demonstrations.npz --out models/swimmer/trex/policy
      --no-progress
    deps:
    - models/swimmer/trex/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/swimmer_trex.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/swimmer/trex/policy/${item.approach}_${item.agent}
  evaluate_trex_swimmer:
    matrix: *id013
    cmd: repro evaluate-policy --params params/swimmer_trex.yaml --policy models/swimmer/trex/policy/${item.approach}_${item.agent}
      --out results/swimmer/metrics/trex/${item.approach}_${item.agent}.json --curve results/swimmer/curves/trex/${item.approach}_${item.agent}.tsv
    deps:
    - models/swimmer/trex/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/swimmer_trex.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/swimmer/metrics/trex/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/swimmer/curves/trex/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  reward_net_thesis_swimmer:
    matrix:
      approach: &id014
      - pair
      - naive_triplet
      seed:
      - 0
      - 1
      - 2
    cmd: repro train-reward --params params/swimmer_thesis.yaml --approach ${item.approach} --seed ${item.seed}
      --demonstrations data/swimmer/demonstrations.npz --out models/swimmer/thesis/reward/${item.approach}_${item.seed}.pt
      --metrics results/swimmer/reward/thesis/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/swimmer/demonstrations.npz
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/swimmer_thesis.yaml:
      - data
      - reward_net
    outs:
    - models/swimmer/thesis/reward/${item.approach}_${item.seed}.pt
    metrics:
    - results/swimmer/reward/thesis/${item.approach}_${item.seed}.json:
        cache: false
  ranking_thesis_swimmer:
    cmd: repro evaluate-ranking --params params/swimmer_thesis.yaml --demonstrations data/swimmer/demonstrations.npz
      --reward-dir models/swimmer/thesis/reward --out results/swimmer/ranking/thesis.json
    deps:
    - data/swimmer/demonstrations.npz
    - models/swimmer/thesis/reward
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/reward.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/evaluation/ranking.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/swimmer_thesis.yaml:
      - data
      - reward_net
      - evaluation
    metrics:
    - results/swimmer/ranking/thesis.json:
        cache: false
  policy_thesis_swimmer:
    matrix: &id015
      approach: *id014
      agent:
      - 0
      - 1
      - 2
    cmd: repro train-policy --params params/swimmer_thesis.yaml --approach ${item.approach} --agent ${item.agent}
      --reward-dir models/swimmer/thesis/reward --demonstrations data/swimmer/demonstrations.npz --out
      models/swimmer/thesis/policy --no-progress
    deps:
    - models/swimmer/thesis/reward/${item.approach}_${item.agent}.pt
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_demonstrations.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/noise_ranking.py
    - ../src/snake_trex/preference/prefnet.py
    - ../src/snake_trex/preference/relabel.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/training.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/relabel.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/swimmer_thesis.yaml:
      - env
      - data
      - rollout
      - reward_net
      - policy
      - relabel
    outs:
    - models/swimmer/thesis/policy/${item.approach}_${item.agent}
  evaluate_thesis_swimmer:
    matrix: *id015
    cmd: repro evaluate-policy --params params/swimmer_thesis.yaml --policy models/swimmer/thesis/policy/${item.approach}_${item.agent}
      --out results/swimmer/metrics/thesis/${item.approach}_${item.agent}.json --curve results/swimmer/curves/thesis/${item.approach}_${item.agent}.tsv
    deps:
    - models/swimmer/thesis/policy/${item.approach}_${item.agent}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/swimmer_thesis.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/swimmer/metrics/thesis/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - results/swimmer/curves/thesis/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  control_swimmer:
    matrix:
      kind:
      - untrained
      - ground_truth
    cmd: repro train-control --params params/swimmer_thesis.yaml --kind ${item.kind} --out models/swimmer/control
      --no-progress
    deps:
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/swimmer_thesis.yaml:
      - env
      - rollout
      - policy
      - controls
    outs:
    - models/swimmer/control/${item.kind}
  evaluate_control_swimmer:
    matrix:
      kind:
      - untrained
      - ground_truth
    cmd: repro evaluate-policy --params params/swimmer_thesis.yaml --policy models/swimmer/control/${item.kind}
      --out results/swimmer/metrics/control/${item.kind}.json --curve results/swimmer/curves/control/${item.kind}.tsv
    deps:
    - models/swimmer/control/${item.kind}
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_envs.py
    - ../src/snake_trex/commands/_metrics.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/rl.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/curriculum.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/model.py
    - ../src/snake_trex/envs/rewards.py
    - ../src/snake_trex/envs/snake.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/envs/tasks.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/pipeline/__init__.py
    - ../src/snake_trex/pipeline/provenance.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/actor.py
    - ../src/snake_trex/rl/checkpoints.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/learned_reward.py
    - ../src/snake_trex/rl/policy.py
    - ../src/snake_trex/rl/ppo.py
    - ../src/snake_trex/rl/ppo_config.py
    - ../src/snake_trex/rl/ppo_maths.py
    - ../src/snake_trex/rl/ppo_update.py
    - ../src/snake_trex/rl/reward_wrapper.py
    - ../src/snake_trex/rl/rollout.py
    - ../src/snake_trex/rl/vec_env.py
    params:
    - params/swimmer_thesis.yaml:
      - env
      - rollout
      - policy
    metrics:
    - results/swimmer/metrics/control/${item.kind}.json:
        cache: false
    plots:
    - results/swimmer/curves/control/${item.kind}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  report_swimmer:
    cmd: repro calibration-report --results results --task swimmer --params params/swimmer_thesis.yaml
      --setting trex=params/swimmer_trex.yaml --setting thesis=params/swimmer_thesis.yaml --out-dir results/swimmer
    deps:
    - results/swimmer/metrics
    - results/swimmer/curves
    - results/swimmer/ranking
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/calibration.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/intervals.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/approaches.py
    - ../src/snake_trex/preference/labels.py
    - ../src/snake_trex/preference/losses.py
    - ../src/snake_trex/preference/reward_inputs.py
    - ../src/snake_trex/preference/subtrajectories.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/preference/trajectories.py
    - ../src/snake_trex/registry.py
    - ../src/snake_trex/report/__init__.py
    - ../src/snake_trex/report/calibration.py
    - ../src/snake_trex/report/calibration_files.py
    - ../src/snake_trex/report/calibration_question.py
    - ../src/snake_trex/report/calibration_question_render.py
    - ../src/snake_trex/report/calibration_render.py
    - ../src/snake_trex/report/calibration_summary.py
    - ../src/snake_trex/report/markdown.py
    - ../src/snake_trex/report/profile_figure.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - params/swimmer_trex.yaml: null
    - params/swimmer_thesis.yaml: null
    outs:
    - results/swimmer/agents.csv:
        cache: false
    - results/swimmer/agents.png:
        cache: false
    - results/swimmer/profiles.png:
        cache: false
    - results/swimmer/section.md:
        cache: false
    metrics:
    - results/swimmer/summary.json:
        cache: false
  results:
    cmd: repro calibration-page --section results/halfcheetah/section.md --section results/hopper/section.md
      --section results/swimmer/section.md --out results/results.md
    deps:
    - results/halfcheetah/section.md
    - results/hopper/section.md
    - results/swimmer/section.md
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/calibration.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/report/__init__.py
    - ../src/snake_trex/report/calibration_page.py
    outs:
    - results/results.md:
        cache: false
