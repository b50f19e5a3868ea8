"""Preference learning (sections 2.3, 4.1-4.3).

Trajectories, sub-trajectories, labels, approaches, losses, PrefNet and its training.
"""
