# Switch: the thesis' Pair nets with T-REX's wrapper only: the mean of the approach's nets,
# each r̂ divided by its own running std and clipped to +-10, a control cost of 0.1.
reward_net:
  approaches: [pair]
policy:
  reward_ensemble: mean
  net_normalization: running_std
  ctrl_cost: 0.1
