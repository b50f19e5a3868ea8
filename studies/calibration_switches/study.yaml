# The calibration's switch study (issue 19; moved out of calibration/dvc.yaml by issue 27):
# the thesis' Pair set-up on HalfCheetah-v5 with one piece of T-REX's recipe switched in
# at a time. Declared before the first results (docs/calibration.md, "Switching one piece
# at a time"); its results are of one run of commit 4113f5a (results/README.md).
#
# Question: the thesis' set-up (b) misses the goal on HalfCheetah-v5 where T-REX's recipe
# (a) reaches it; which of (a)'s pieces makes the difference?
#
# Each switch is the task's thesis params (../../calibration/params/<task>_thesis.yaml)
# with the overlay switches/<switch>.yaml, on the calibration's demonstrations
# (../../calibration/data/<task>/demonstrations.npz) and measured against its controls
# (../../calibration/results/<task>/metrics/control/): nets of seeds 0-2 and agents 0-2
# (agent a on net a, or on the mean of the three for the wrapper), 1 M steps each.
#
# Criterion, the goal's: the number of the 3 agents whose true return with the mean
# action ends above the best training demonstration's, and every agent above the
# untrained control; reported beside each switch's mean true return. A switch that alone
# makes (b) reach what (a) reaches names the piece that makes the difference. Every
# switch's rows are committed, the ones that change nothing included.

task: halfcheetah
switches:              # switches/<name>.yaml: what changes from (b) Pair
  - labels             # T-REX's labels (trex_pair, pairs of two trajectories by return), BCE kept
  - loss               # the Bradley-Terry loss on the thesis' Pair labels
  - training           # T-REX's net training (Adam 1e-4, 80 epochs, decay 0.02, 80/20, last epoch)
  - wrapper            # T-REX's wrapper: mean of the 3 nets, per-net running std, clip 10, ctrl 0.1
