"""How well a reward net ranks demonstrations: NDCG (section 5.1, eqs. 5.1-5.3) and the
Pearson / Spearman correlation of ĝ with the ground-truth return (section 5.3), and
Kendall's τ beside them (beyond the thesis).

Pure functions over predicted and true returns; the ``evaluate-ranking`` stage reads the
nets and demonstrations and writes what these return.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from snake_trex.evaluation import metrics


def random_reference(n: int, n_permutations: int, seed: int) -> dict[str, object]:
    """Best, worst and random-permutation NDCG of a ranking of ``n`` trajectories."""
    summary = metrics.random_ndcg_summary(n, n_permutations, np.random.default_rng(seed))
    return {
        "n": n,
        "best": metrics.best_ndcg(n),
        "worst": metrics.worst_ndcg(n),
        "random_mean": summary.mean,
        "random_std": summary.std,
        "random_quantiles": dict(
            zip((str(q) for q in summary.quantile_levels), summary.quantiles, strict=True)
        ),
    }


def ranking_scores(
    g_train: np.ndarray, g_test: np.ndarray, true_train: np.ndarray, true_test: np.ndarray
) -> dict[str, object]:
    """NDCG of the predicted returns' order, and their correlations (Pearson, Spearman,
    Kendall's τ_b) with the true returns.

    ``g_*`` are ĝ of the training / extrapolation trajectories (in checkpoint order, the
    order NDCG's relevance is defined by), ``true_*`` their ground-truth returns.
    """
    return {
        "ndcg_train": metrics.ndcg_of_returns(g_train),
        "ndcg_test": metrics.ndcg_of_returns(g_test),
        "pearson_train": metrics.pearson(g_train, true_train),
        "spearman_train": metrics.spearman(g_train, true_train),
        "pearson_test": metrics.pearson(g_test, true_test),
        "spearman_test": metrics.spearman(g_test, true_test),
        "kendall_train": metrics.kendall(g_train, true_train),
        "kendall_test": metrics.kendall(g_test, true_test),
        "predicted_returns": [float(x) for x in np.concatenate([g_train, g_test])],
    }


def reference_for_splits(sizes: Sequence[tuple[str, int]], n_permutations: int, seed: int):  # type: ignore[no-untyped-def]
    """:func:`random_reference` of every split, each drawn with the same seed."""
    return {name: random_reference(n, n_permutations, seed) for name, n in sizes}
