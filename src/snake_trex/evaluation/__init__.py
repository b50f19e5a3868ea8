"""Evaluation of the method: what the learned reward prefers (the reward probe)."""
