"""The thesis' hyperparameter tables A.1-A.3 and their check against ``params.yaml``.

``paper_tables/table_A_{1,2,3}.csv`` hold, per printed row, the name and description as
printed, the printed value, its normalised reading (``Value``) and the ``params.yaml`` key
path that must carry it (``params_key``). The printed values live only in those CSVs
(project rule: thesis numbers stay in ``paper_tables/``). Key mapping (thesis appendix
A.1.1 -> ``demonstrator.``, A.1.2 -> ``policy.``):

* ``max_timesteps`` -> ``total_timesteps``
* ``timesteps_per_actorbatch`` -> ``n_steps_total`` (SB3 ``n_steps`` x ``n_envs``)
* ``clip_param`` -> ``clip_range``; ``entcoeff`` -> ``ent_coef``
* ``optim_epochs`` -> ``n_epochs``; ``optim_stepsize`` -> ``learning_rate``;
  ``optim_batchsize`` -> ``batch_size``
* ``gamma`` -> ``gamma``; ``lam`` -> ``gae_lambda``; ``schedule`` -> ``schedule``

Appendix A.2 (table A.3, reward function): ``split_ratio``, ``epochs``, ``lr`` ->
``reward_net.split_ratio`` / ``.epochs`` / ``.lr``; the printed row ``adam | optimizer |
-`` is read as ``reward_net.optimizer = adam``.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from snake_trex.report.tables import TableFileError

HYPERPARAMETER_TABLES: tuple[str, ...] = ("table_A_1", "table_A_2", "table_A_3")
HYPERPARAMETER_COLUMNS: tuple[str, ...] = (
    "Hyperparameter Name",
    "Description",
    "Printed value",
    "Value",
    "params_key",
)


def default_paper_dir() -> Path:
    """``paper_tables/`` of the source checkout (``src/snake_trex/../../paper_tables``)."""
    return Path(__file__).resolve().parents[3] / "paper_tables"


@dataclass(frozen=True)
class Hyperparameter:
    """One printed row of tables A.1-A.3 with the ``params.yaml`` key that must match it."""

    table: str
    name: str
    description: str
    printed: str
    value: str
    params_key: str


def read_hyperparameter_table(path: Path | str) -> list[Hyperparameter]:
    """Read one of ``table_A_{1,2,3}.csv``; :class:`TableFileError` if missing/malformed."""
    path = Path(path)
    if not path.is_file():
        raise TableFileError(path, "file is missing")
    with path.open(encoding="utf-8", newline="") as fh:
        rows = [r for r in csv.reader(fh) if any(c.strip() for c in r)]
    if not rows:
        raise TableFileError(path, "file is empty")
    header = [h.strip() for h in rows[0]]
    if tuple(header) != HYPERPARAMETER_COLUMNS:
        raise TableFileError(path, f"header {header}, expected {list(HYPERPARAMETER_COLUMNS)}")
    out: list[Hyperparameter] = []
    for lineno, r in enumerate(rows[1:], start=2):
        if len(r) != len(header):
            raise TableFileError(path, f"line {lineno}: {len(r)} fields, expected {len(header)}")
        name, desc, printed, value, key = (c.strip() for c in r)
        if not key or not value:
            raise TableFileError(path, f"line {lineno}: empty Value or params_key")
        out.append(Hyperparameter(path.stem, name, desc, printed, value, key))
    return out


def lookup_key(params: Mapping[str, Any], dotted: str) -> Any:
    """``params['a']['b']`` for ``'a.b'``; ``KeyError(dotted)`` if any part is absent."""
    node: Any = params
    for part in dotted.split("."):
        if not isinstance(node, Mapping) or part not in node:
            raise KeyError(dotted)
        node = node[part]
    return node


def values_match(expected: str, actual: Any) -> bool:
    """Numeric cells compare as numbers (relative 1e-9), others as case-insensitive text."""
    try:
        exp_num = float(expected)
    except ValueError:
        return isinstance(actual, str) and actual.strip().lower() == expected.strip().lower()
    if isinstance(actual, bool) or not isinstance(actual, int | float | str):
        return False
    try:
        act_num = float(actual)
    except ValueError:
        return False
    return math.isclose(exp_num, act_num, rel_tol=1e-9, abs_tol=0.0)


def check_hyperparameters(
    params: Mapping[str, Any], paper_dir: Path | str | None = None
) -> list[str]:
    """Mismatches between ``params`` (parsed ``params.yaml``) and tables A.1-A.3.

    Returns one message per printed hyperparameter whose key is missing or whose value
    differs, e.g. ``"table_A_1 max_timesteps: demonstrator.total_timesteps = 1000, thesis
    prints '2 thousand' (read as 2000)"``; an empty list means everything matches.
    """
    directory = Path(paper_dir) if paper_dir is not None else default_paper_dir()
    problems: list[str] = []
    for table in HYPERPARAMETER_TABLES:
        for hp in read_hyperparameter_table(directory / f"{table}.csv"):
            try:
                actual = lookup_key(params, hp.params_key)
            except KeyError:
                problems.append(
                    f"{table} {hp.name}: params.yaml has no key {hp.params_key} "
                    f"(thesis prints {hp.printed!r}, read as {hp.value})"
                )
                continue
            if not values_match(hp.value, actual):
                problems.append(
                    f"{table} {hp.name}: {hp.params_key} = {actual!r}, "
                    f"thesis prints {hp.printed!r} (read as {hp.value})"
                )
    return problems
