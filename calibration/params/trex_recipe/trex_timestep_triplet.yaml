# T-REX's recipe with the thesis' timestep labels on triplets (issue 27): Triplet (eq. 4.2a
# with its consistency check) and NaiveTriplet (without), the listwise Plackett-Luce loss
# over each triplet's order (the tie rule of snake_trex.preference.losses). Everything else
# as <task>_trex.yaml.
reward_net:
  approaches: [triplet, naive_triplet]
  loss: plackett_luce
