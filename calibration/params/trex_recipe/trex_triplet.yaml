# T-REX's recipe with T-REX's labels on triplets (issue 27): tuples of three snippets from
# three trajectories ordered by ground-truth return, the listwise Plackett-Luce loss (its
# pairwise case is T-REX's Bradley-Terry). Everything else as <task>_trex.yaml.
reward_net:
  approaches: [trex_triplet]
  loss: plackett_luce
