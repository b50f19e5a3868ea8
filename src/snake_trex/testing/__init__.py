"""Test helpers shipped with the package so every test module can reuse them.

* :mod:`snake_trex.testing.synthetic` -- simulator-free trajectories with a known
  per-state reward whose quality rises with the checkpoint timestep.
* :mod:`snake_trex.testing.strategies` -- hypothesis strategies (imports hypothesis,
  a test dependency, so it is not imported here).
"""
