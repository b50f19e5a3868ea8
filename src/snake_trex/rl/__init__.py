"""Reinforcement-learning stages on stable-baselines3 (sections 4.1, 4.4, 5.2)."""
