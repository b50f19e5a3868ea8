# Switch: the thesis' set-up (Pair, BCE) with T-REX's net training only: Adam 1e-4, 80
# epochs, L2 0.01 Σw² (decay 0.02), 80/20 split, the last epoch kept.
reward_net:
  approaches: [pair]
  split_ratio: 0.8
  epochs: 80
  lr: 0.0001
  keep: last
  weight_decay: 0.02
