# Smoke profile: the same DAG as params.yaml with tiny budgets, for tests and a first look
# (`make smoke`). Numbers it produces mean nothing; only that every stage runs.
env:
  episode_length: 100
demonstrator:
  total_timesteps: 9216  # 9 checkpoints: n_train + n_test
  n_steps_total: 1024
  batch_size: 128
  n_epochs: 2
  checkpoint_every: 1000
  curriculum:
    warmup_episodes: 4
rollout:
  steps: 50  # demonstrations, evaluations and the media stage's GIFs (17 frames)
data:
  n_train: 6
  n_test: 3
  n_sub: 10
  sub_len: 20
reward_net:
  seeds: [0, 1]
  epochs: 2
policy:
  total_timesteps: 2048
  n_steps_total: 1024
  batch_size: 128
  n_epochs: 2
  agents: [0]  # one agent per approach: the tests need the shape of every output, not a spread
  min_distance: 0.0
evaluation:
  random_permutations: 500
