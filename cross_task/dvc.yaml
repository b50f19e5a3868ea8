# The cross-task pipeline (issue 28, item 5; docs/calibration.md "Does ranking quality
# predict RL success?"): per arm of HalfCheetah-v5, Hopper-v5, Swimmer-v5 (the calibration
# pipeline's results) and the snake (the main pipeline's), the nets' ranking of the
# extrapolation demonstrations against the fraction of agents passing. Run with
# `make cross-task`: its deps are outs of both pipelines, so `dvc repro` here first runs
# whatever of either is stale (neither pipeline's own `dvc repro` runs this stage).
# Written by cross_task/generate.py: edit that, not this file. Paths are relative to this
# directory. Source deps: every file the stage's `repro` command can reach.
stages:
  ranking_vs_rl:
    cmd: repro ranking-vs-rl --task halfcheetah=../calibration/results/halfcheetah --task hopper=../calibration/results/hopper
      --task swimmer=../calibration/results/swimmer --snake-params ../params.yaml --snake-ranking ../repro/metrics/ranking.json
      --snake-metrics ../repro/metrics --out results/ranking_vs_rl.md --figure results/ranking_vs_rl.png
    deps:
    - ../calibration/results/halfcheetah/summary.json
    - ../calibration/results/halfcheetah/ranking
    - ../calibration/results/hopper/summary.json
    - ../calibration/results/hopper/ranking
    - ../calibration/results/swimmer/summary.json
    - ../calibration/results/swimmer/ranking
    - ../repro/metrics/ranking.json
    - ../repro/metrics/control/untrained.json
    - ../repro/metrics/policy/pair_0.json
    - ../repro/metrics/policy/pair_1.json
    - ../repro/metrics/policy/pair_2.json
    - ../repro/metrics/policy/pair_3.json
    - ../repro/metrics/policy/pair_4.json
    - ../repro/metrics/policy/triplet_0.json
    - ../repro/metrics/policy/triplet_1.json
    - ../repro/metrics/policy/triplet_2.json
    - ../repro/metrics/policy/triplet_3.json
    - ../repro/metrics/policy/triplet_4.json
    - ../repro/metrics/policy/naive_triplet_0.json
    - ../repro/metrics/policy/naive_triplet_1.json
    - ../repro/metrics/policy/naive_triplet_2.json
    - ../repro/metrics/policy/naive_triplet_3.json
    - ../repro/metrics/policy/naive_triplet_4.json
    - ../src/snake_trex/__init__.py
    - ../src/snake_trex/_kernels.py
    - ../src/snake_trex/cli.py
    - ../src/snake_trex/commands/__init__.py
    - ../src/snake_trex/commands/_common.py
    - ../src/snake_trex/commands/_params.py
    - ../src/snake_trex/commands/crosstask.py
    - ../src/snake_trex/config.py
    - ../src/snake_trex/envs/__init__.py
    - ../src/snake_trex/envs/input_groups.py
    - ../src/snake_trex/envs/task_ids.py
    - ../src/snake_trex/evaluation/__init__.py
    - ../src/snake_trex/evaluation/controls.py
    - ../src/snake_trex/evaluation/intervals.py
    - ../src/snake_trex/evaluation/metrics.py
    - ../src/snake_trex/io.py
    - ../src/snake_trex/preference/__init__.py
    - ../src/snake_trex/preference/train_config.py
    - ../src/snake_trex/report/__init__.py
    - ../src/snake_trex/report/calibration_files.py
    - ../src/snake_trex/report/calibration_summary.py
    - ../src/snake_trex/report/ranking_vs_rl.py
    - ../src/snake_trex/report/ranking_vs_rl_files.py
    - ../src/snake_trex/report/ranking_vs_rl_render.py
    - ../src/snake_trex/report/study.py
    - ../src/snake_trex/rl/__init__.py
    - ../src/snake_trex/rl/curves.py
    - ../src/snake_trex/rl/ppo_config.py
    params:
    - ../params.yaml:
      - env.task
      - reward_net.approaches
      - policy.agents
      - policy.min_distance
      - policy.log_std_init
    outs:
    - results/ranking_vs_rl.md:
        cache: false
    - results/ranking_vs_rl.png:
        cache: false
