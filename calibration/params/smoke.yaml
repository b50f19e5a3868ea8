# Smoke profile of the calibration pipeline: every params file of calibration/params/ with
# these tiny budgets (`make calibrate-smoke`, tests/test_calibration_pipeline.py). Numbers
# it produces mean nothing; only that every stage runs.
demonstrator:
  total_timesteps: 8192  # 8 checkpoints, one every 1,024 steps: n_train + n_test
  checkpoint_every: 1024
  n_steps_total: 1024
  batch_size: 128
  n_epochs: 2
rollout:
  steps: 120
data:
  n_train: 5
  n_test: 3
  n_sub: 20
  sub_len: 20
reward_net:
  epochs: 2
policy:
  total_timesteps: 2048
  n_steps_total: 1024
  batch_size: 128
  n_epochs: 2
evaluation:
  random_permutations: 200
