# The initial std that lost the declared rule of docs/rl.md ("The initial std", issue 29):
# std 0.37 (log_std_init -1), this project's default before. An overlay of params.yaml:
#   repro params --overlay params/initial_std_0.37.yaml --out params.yaml
# Its numbers, from its ranking half at faecc09 on an AMD EPYC (2 cores), beside std 1.0's
# (studies/initial_std/results/, by studies/initial_std/compare.py):
#   tau cells                  std 0.37   std 1.0   (the printed values: paper_tables/)
#   table 5.3 Mean                924.60     873.64
#   table 5.3 Max                 964.43     954.93
#   table 5.4 Mean (m)              4.00       4.03
#   table 5.4 Max  (m)              5.18       4.89
#   d (mean relative error)     0.1037     0.1008
#   c (pass cells of 110)           56         56
# d higher and c equal: std 0.37 does not dominate, so PPO1's std 1.0 is the default.
demonstrator:
  log_std_init: -1.0
policy:
  log_std_init: -1.0
