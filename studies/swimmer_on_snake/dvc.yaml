# Study 5 (issue 28, item 4; docs/rl.md, "Study 5"): study 4's variants on the snake,
# T-REX's recipe (swimmer_trex.yaml's keys) on ../../params.yaml, 3 nets, 3 agents, the
# controls on the same seeds, D-REX's noise roll-outs of the last training checkpoint, the
# snake's probe and study 2's criterion (walks). One variant = one DVC experiment; the
# declaration is study.yaml.
# Written by studies/swimmer_on_snake/generate.py: edit that, not this file. Paths are
# relative to this directory. Source deps: every file a stage's `repro` command can reach.
stages:
  demonstrate:
    cmd: repro demonstrate --out data/checkpoints --no-progress
    deps:
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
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
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/demonstrator.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - env
    - demonstrator
    outs:
    - data/checkpoints
  rollout:
    cmd: repro rollout --checkpoints data/checkpoints --out data/demonstrations.npz --summary metrics/demonstrations.json
      --curve curves/demonstrator.tsv --no-progress
    deps:
    - data/checkpoints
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
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - env
    - rollout
    outs:
    - data/demonstrations.npz
    metrics:
    - metrics/demonstrations.json:
        cache: false
    plots:
    - curves/demonstrator.tsv:
        cache: false
  noise_rollout:
    cmd: repro rollout-noise --checkpoints data/checkpoints --out data/noise_demonstrations.npz --summary
      metrics/noise_demonstrations.json --no-progress --last-training
    deps:
    - data/checkpoints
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
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/preference/trajectories.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/actor.py
    - ../../src/snake_trex/rl/checkpoints.py
    - ../../src/snake_trex/rl/noise_rollout.py
    - ../../src/snake_trex/rl/ppo.py
    - ../../src/snake_trex/rl/ppo_config.py
    - ../../src/snake_trex/rl/ppo_maths.py
    - ../../src/snake_trex/rl/ppo_update.py
    - ../../src/snake_trex/rl/rollout.py
    - ../../src/snake_trex/rl/vec_env.py
    params:
    - env
    - rollout
    - noise_rollout
    - data.n_train
    outs:
    - data/noise_demonstrations.npz
    metrics:
    - metrics/noise_demonstrations.json:
        cache: false
  reward_net:
    matrix:
      approach: ${reward_net.approaches}
      seed: ${reward_net.seeds}
    cmd: repro train-reward --approach ${item.approach} --seed ${item.seed} --demonstrations data/demonstrations.npz
      --noise-demonstrations data/noise_demonstrations.npz --out models/reward/${item.approach}_${item.seed}.pt
      --metrics metrics/reward/${item.approach}_${item.seed}.json --no-progress
    deps:
    - data/demonstrations.npz
    - data/noise_demonstrations.npz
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
    - data
    - reward_net
    outs:
    - models/reward/${item.approach}_${item.seed}.pt
    metrics:
    - metrics/reward/${item.approach}_${item.seed}.json:
        cache: false
  ranking:
    cmd: repro evaluate-ranking --demonstrations data/demonstrations.npz --reward-dir models/reward --out
      metrics/ranking.json
    deps:
    - data/demonstrations.npz
    - models/reward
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
    - data
    - reward_net
    - evaluation
    metrics:
    - metrics/ranking.json:
        cache: false
  policy:
    matrix:
      approach: ${reward_net.approaches}
      agent: ${policy.agents}
    cmd: repro train-policy --approach ${item.approach} --agent ${item.agent} --reward-dir models/reward
      --demonstrations data/demonstrations.npz --out models/policy --no-progress
    deps:
    - models/reward
    - data/demonstrations.npz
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
    cmd: repro evaluate-policy --policy models/policy/${item.approach}_${item.agent} --out metrics/policy/${item.approach}_${item.agent}.json
      --curve curves/policy/${item.approach}_${item.agent}.tsv
    deps:
    - models/policy/${item.approach}_${item.agent}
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
    - env
    - rollout
    - policy.min_distance
    - policy.evaluation_seeds
    - policy.table_protocol
    metrics:
    - metrics/policy/${item.approach}_${item.agent}.json:
        cache: false
    plots:
    - curves/policy/${item.approach}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  control:
    matrix:
      kind: ${controls.kinds}
      agent: ${policy.agents}
    cmd: repro train-control --kind ${item.kind} --seed ${item.agent} --out models/control/${item.agent}
      --no-progress
    deps:
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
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
    - env
    - rollout.target_velocity
    - policy.total_timesteps
    - policy.n_steps_total
    - policy.clip_range
    - policy.ent_coef
    - policy.n_epochs
    - policy.learning_rate
    - policy.batch_size
    - policy.gamma
    - policy.gae_lambda
    - policy.schedule
    - policy.n_envs
    - policy.vec_env
    - policy.update
    - policy.inference
    - policy.net_arch
    - policy.log_std_init
    - policy.vf_coef
    - policy.max_grad_norm
    - policy.clip_obs
    - policy.agents
    - policy.normalize_reward
    - controls
    outs:
    - models/control/${item.agent}/${item.kind}
  evaluate_control:
    matrix:
      kind: ${controls.kinds}
      agent: ${policy.agents}
    cmd: repro evaluate-policy --policy models/control/${item.agent}/${item.kind} --out metrics/control/${item.kind}_${item.agent}.json
      --curve curves/control/${item.kind}_${item.agent}.tsv
    deps:
    - models/control/${item.agent}/${item.kind}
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
    - env
    - rollout
    - policy.min_distance
    - policy.evaluation_seeds
    - policy.table_protocol
    metrics:
    - metrics/control/${item.kind}_${item.agent}.json:
        cache: false
    plots:
    - curves/control/${item.kind}_${item.agent}.tsv:
        cache: false
        x: timestep
        y: ground_truth_return
  probe:
    cmd: repro probe --demonstrations data/demonstrations.npz --reward-dir models/reward --policy-dir
      models/policy --out probe/probe.csv --attribution probe/attribution.csv
    deps:
    - data/demonstrations.npz
    - models/reward
    - models/policy
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_demonstrations.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/evaluation.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/curriculum.py
    - ../../src/snake_trex/envs/gait.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/model.py
    - ../../src/snake_trex/envs/rewards.py
    - ../../src/snake_trex/envs/snake.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/envs/tasks.py
    - ../../src/snake_trex/evaluation/__init__.py
    - ../../src/snake_trex/evaluation/attribution.py
    - ../../src/snake_trex/evaluation/probe.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/prefnet.py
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
    - env
    - rollout
    - data
    - reward_net
    - policy
    plots:
    - probe/probe.csv:
        cache: false
    - probe/attribution.csv:
        cache: false
  summary:
    cmd: repro study-summary --criterion walks --metrics metrics --curves curves --out metrics/summary.json
    deps:
    - metrics/policy
    - metrics/control
    - curves/policy
    - curves/control
    - ../../src/snake_trex/__init__.py
    - ../../src/snake_trex/_kernels.py
    - ../../src/snake_trex/cli.py
    - ../../src/snake_trex/commands/__init__.py
    - ../../src/snake_trex/commands/_common.py
    - ../../src/snake_trex/commands/_params.py
    - ../../src/snake_trex/commands/study.py
    - ../../src/snake_trex/config.py
    - ../../src/snake_trex/envs/__init__.py
    - ../../src/snake_trex/envs/input_groups.py
    - ../../src/snake_trex/envs/task_ids.py
    - ../../src/snake_trex/evaluation/__init__.py
    - ../../src/snake_trex/evaluation/controls.py
    - ../../src/snake_trex/evaluation/intervals.py
    - ../../src/snake_trex/io.py
    - ../../src/snake_trex/preference/__init__.py
    - ../../src/snake_trex/preference/train_config.py
    - ../../src/snake_trex/report/__init__.py
    - ../../src/snake_trex/report/calibration_summary.py
    - ../../src/snake_trex/report/study.py
    - ../../src/snake_trex/rl/__init__.py
    - ../../src/snake_trex/rl/curves.py
    - ../../src/snake_trex/rl/ppo_config.py
    params:
    - reward_net.approaches
    - policy.agents
    - policy.min_distance
    metrics:
    - metrics/summary.json:
        cache: false
