# T-REX's recipe with the thesis' timestep labels on pairs (issue 27): the thesis' Pair
# (eq. 4.1a, monotonicity check) with T-REX's Bradley-Terry loss. Everything else as
# <task>_trex.yaml.
reward_net:
  approaches: [pair]
  loss: bradley_terry
