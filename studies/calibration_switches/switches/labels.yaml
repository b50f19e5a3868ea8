# Switch (calibration, docs/calibration.md): the thesis' set-up with T-REX's labels only:
# pairs of two trajectories ranked by ground-truth return, BCE as the thesis, one net per agent.
reward_net:
  approaches: [trex_pair]
