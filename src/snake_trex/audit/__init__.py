"""Judging the regenerated tables against the thesis as printed.

Tolerances, claims and the thesis' self-audit.
"""
