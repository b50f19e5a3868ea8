# Switch: the thesis' set-up (Pair labels by timestep) with T-REX's Bradley-Terry loss only.
reward_net:
  approaches: [pair]
  loss: bradley_terry
