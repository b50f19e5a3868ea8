"""The random-ranking NDCG reference: quantiles of NDCG over random permutations (5.1)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

# =========================================================================== random NDCG


class RandomNdcg:
    """NDCG of uniformly random rankings of N items, via :mod:`snake_trex.evaluation.metrics`.

    ``samples(n, n_permutations, seed, mean_of)`` draws ``n_permutations * mean_of``
    permutations from ``numpy.random.default_rng(seed)`` and averages them in groups of
    ``mean_of`` (the distribution of a mean over ``mean_of`` random rankings). Cached.
    """

    def __init__(self, sampler: Callable[[int, int, int], Sequence[float]] | None = None) -> None:
        self._sampler = sampler or _metrics_sampler
        self._cache: dict[tuple[int, int, int], Any] = {}

    def samples(self, n: int, n_permutations: int, seed: int, mean_of: int = 1) -> Any:
        import numpy as np

        key = (n, n_permutations * mean_of, seed)
        if key not in self._cache:
            self._cache[key] = np.asarray(self._sampler(*key), dtype=float)
        draws = self._cache[key]
        return draws.reshape(n_permutations, mean_of).mean(axis=1)

    def quantile(self, n: int, q: float, n_permutations: int, seed: int, mean_of: int = 1) -> float:
        import numpy as np

        return float(np.quantile(self.samples(n, n_permutations, seed, mean_of), q))

    def interval(
        self, n: int, coverage: float, n_permutations: int, seed: int
    ) -> tuple[float, float, float]:
        """Central ``coverage`` interval and mean of single-permutation NDCG."""
        import numpy as np

        s = self.samples(n, n_permutations, seed)
        lo, hi = np.quantile(s, [(1 - coverage) / 2, (1 + coverage) / 2])
        return float(lo), float(hi), float(s.mean())


def _metrics_sampler(n: int, count: int, seed: int) -> Sequence[float]:
    """``count`` NDCG values of random permutations of length ``n`` (snake_trex.evaluation.metrics),
    drawn in chunks of 5000 from ``numpy.random.default_rng(seed)`` to bound memory."""
    import numpy as np

    from snake_trex.evaluation import metrics

    rng = np.random.default_rng(seed)
    chunks = [
        metrics.random_ndcg_samples(n, min(5000, count - start), rng)
        for start in range(0, count, 5000)
    ]
    return np.concatenate(chunks)


#: Shared cache of random-permutation NDCG (deterministic given n, count and seed).
DEFAULT_RANDOM_NDCG = RandomNdcg()
