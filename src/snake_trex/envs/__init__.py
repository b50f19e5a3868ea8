"""Simulated snake robot environments (thesis section 2.4)."""
