"""A performance-profile figure as PNG bytes (Agarwal et al. 2021; drawn by rliable's
``plot_performance_profiles``), for :mod:`~snake_trex.report.figures` and the calibration
report, which writes its files only once everything is computed."""

from __future__ import annotations

import io
from collections.abc import Mapping
from typing import Any

import numpy as np


def performance_profile_png(
    profiles: Mapping[str, Any],
    title: str,
    labels: Mapping[str, str],
    colours: Mapping[str, str],
) -> bytes:
    """PNG of every profile (name -> :class:`snake_trex.evaluation.intervals.Profile`, all
    on one τ grid): the fraction of agents with a normalised score above τ and its
    bootstrap band, named ``labels[name]`` in ``colours[name]``. ValueError for no
    profiles or different grids."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from rliable import plot_utils

    if not profiles:
        raise ValueError("profiles: nothing to draw")
    names = list(profiles)
    taus = np.asarray(profiles[names[0]].taus)
    if any(not np.array_equal(profiles[n].taus, taus) for n in names):
        raise ValueError("profiles: every approach needs the same τ grid")
    fig, ax = plt.subplots(figsize=(6.5, 4))
    plot_utils.plot_performance_profiles(
        {labels[n]: np.asarray(profiles[n].fraction) for n in names},
        taus,
        performance_profile_cis={
            labels[n]: (np.asarray(profiles[n].low), np.asarray(profiles[n].high)) for n in names
        },
        ax=ax,
        colors={labels[n]: colours[n] for n in names},
        xlabel="normalised score τ (0: untrained, 1: ground-truth control)",
        ylabel="fraction of agents with score > τ",
        labelsize="medium",
        ticklabelsize="small",
    )
    ax.axvline(1.0, color="grey", ls=":", lw=0.8)
    ax.set_title(title, fontsize=10)
    ax.legend(fontsize=8, loc="upper right")
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=120, bbox_inches="tight", metadata={"Software": None})
    plt.close(fig)
    return buffer.getvalue()
