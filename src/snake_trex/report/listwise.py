"""The listwise extension page (beyond the thesis; issue 27, item 6): the snake's ranking
half with the thesis' approaches trained on the listwise loss, beside the thesis-loss nets.

Both losses' nets are read from ``evaluate-ranking`` files (the thesis' nets:
``repro/metrics/ranking.json``; the extension's: ``--listwise``). Per approach the page
holds the cells of tables 5.1 and 5.2 (NDCG on the training and the extrapolation
trajectories, with the constant Number of trajectories, Best, Worst and Random columns),
5.5 and 5.6 (Pearson and Spearman correlation of ĝ with the ground-truth return on the
training trajectories) and Kendall's τ_b on the same trajectories, each as Mean and Span
over the seeds (the thesis' convention, :func:`snake_trex.report.builders.summary_statistics`)
for each loss, and the difference of the means. Every net counts: section 5's 1 m rule
selects nets by their agents, and the extension trains none. It is a page of its own,
never a row of the thesis' tables (``repro/tables/``), so the audit never sees it.

Pure apart from :func:`read_ranking_file`; ``repro listwise-page`` writes the page and
its CSV (every net's value and the summaries).
"""

from __future__ import annotations

import csv
import io
import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from snake_trex.io import FileProblem
from snake_trex.report.builders import summary_statistics
from snake_trex.report.markdown import markdown_table
from snake_trex.report.tables import N_COLUMN, NDCG_COLUMN_NAMES, NET_COLUMN_NAMES, TABLE_SPECS

SPLITS = ("train", "test")
REFERENCE_KEYS = ("n", "best", "worst", "random_mean")
"""What each split's ``reference`` of a ranking file must hold (numbers)."""


@dataclass(frozen=True)
class PageTable:
    """One table of the page: the ranking file's ``key`` per net, on the ``split``'s
    trajectories, beside the thesis' table ``beside`` (None: no thesis table)."""

    key: str
    split: str
    beside: str | None
    caption: str

    @property
    def ndcg(self) -> bool:
        return self.key.startswith("ndcg_")


PAGE_TABLES: tuple[PageTable, ...] = (
    PageTable("ndcg_train", "train", "table_5_1", "NDCG on the training data"),
    PageTable("ndcg_test", "test", "table_5_2", "NDCG on the extrapolation data"),
    PageTable(
        "pearson_train", "train", "table_5_5", "ρ_Pearson of ĝ and the ground truth, training data"
    ),
    PageTable(
        "spearman_train",
        "train",
        "table_5_6",
        "ρ_Spearman of ĝ and the ground truth, training data",
    ),
    PageTable(
        "kendall_train",
        "train",
        None,
        "Kendall's τ_b of ĝ and the ground truth, training data",
    ),
)
METRIC_KEYS = tuple(t.key for t in PAGE_TABLES)
NDCG_CONSTANTS = ("Best", "Worst", "Random")


@dataclass(frozen=True)
class RankingFile:
    """The parts of one ``evaluate-ranking`` file the page reads, checked."""

    path: Path
    loss: str
    reference: Mapping[str, Mapping[str, float]]
    ground_truth_returns: tuple[float, ...]
    values: Mapping[str, Mapping[str, Mapping[int, float]]]  # metric -> approach -> seed
    provenance: Mapping[str, Any]


def _number(value: Any, path: Path, key: str, nan: bool = False) -> float:
    """A number of the file (NaN allowed where ``nan``: the correlation of a net predicting
    one constant return is undefined), or :class:`FileProblem` naming ``key``."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise FileProblem(path, f"{key}: expected a number, got {value!r}")
    if not (math.isfinite(value) or (nan and math.isnan(value))):
        raise FileProblem(path, f"{key}: expected a finite number, got {value!r}")
    return float(value)


def _mapping(value: Any, path: Path, key: str) -> Mapping[str, Any]:
    if not isinstance(value, dict):
        raise FileProblem(path, f"{key}: expected an object, got {type(value).__name__}")
    return value


def parse_ranking(
    data: Any, path: Path, loss: str, approaches: Sequence[str], seeds: Sequence[int]
) -> RankingFile:
    """Check an ``evaluate-ranking`` file's ``data``: written for ``loss``, a net of every
    approach and seed with every metric of the page, the references of both splits."""
    root = _mapping(data, path, "<root>")
    written = root.get("loss")
    if written != loss:
        raise FileProblem(path, f"loss: {written!r}, but the params' loss here is {loss!r}")
    reference_data = _mapping(root.get("reference"), path, "reference")
    reference = {}
    for split in SPLITS:
        entry = _mapping(reference_data.get(split), path, f"reference.{split}")
        reference[split] = {
            k: _number(entry.get(k), path, f"reference.{split}.{k}") for k in REFERENCE_KEYS
        }
    returns = root.get("ground_truth_returns")
    if not isinstance(returns, list):
        raise FileProblem(path, "ground_truth_returns: expected a list of numbers")
    truth = tuple(_number(v, path, f"ground_truth_returns[{i}]") for i, v in enumerate(returns))
    nets = _mapping(root.get("nets"), path, "nets")
    values: dict[str, dict[str, dict[int, float]]] = {m: {} for m in METRIC_KEYS}
    for approach in approaches:
        per_seed = _mapping(nets.get(approach), path, f"nets.{approach}")
        for seed in seeds:
            where = f"nets.{approach}.{seed}"
            record = _mapping(per_seed.get(str(seed)), path, where)
            for table in PAGE_TABLES:
                value = _number(
                    record.get(table.key), path, f"{where}.{table.key}", nan=not table.ndcg
                )
                values[table.key].setdefault(approach, {})[seed] = value
    provenance = _mapping(root.get("provenance"), path, "provenance")
    return RankingFile(path, loss, reference, truth, values, provenance)


def read_ranking_file(
    path: Path, loss: str, approaches: Sequence[str], seeds: Sequence[int]
) -> RankingFile:
    """:func:`parse_ranking` of the file ``path``; :class:`FileProblem` naming it."""
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise FileProblem(path, "file is missing") from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise FileProblem(path, f"not readable JSON ({err})") from None
    return parse_ranking(data, path, loss, approaches, seeds)


def check_same_demonstrations(thesis: RankingFile, listwise: RankingFile) -> None:
    """:class:`FileProblem` naming the listwise file unless both files rank the same
    trajectories (same ground-truth returns) with the same references."""
    if listwise.ground_truth_returns != thesis.ground_truth_returns:
        raise FileProblem(
            listwise.path, f"ranks other demonstrations than {thesis.path} (ground_truth_returns)"
        )
    if listwise.reference != thesis.reference:
        raise FileProblem(listwise.path, f"reference: differs from {thesis.path}'s")


def mean_span(values: Sequence[float]) -> tuple[float, float]:
    """Mean and Span (max - min) over the seeds, as tables 5.1, 5.2, 5.5, 5.6; both NaN if
    a seed's value is (an undefined correlation)."""
    if any(math.isnan(v) for v in values):
        return math.nan, math.nan
    s = summary_statistics(values)
    return s.mean, s.span


@dataclass(frozen=True)
class Cell:
    """One value of the CSV: a net's (``row`` its seed) or a summary (``Mean``, ``Span``)."""

    metric: str
    beside: str
    trajectories: str
    n: int
    approach: str
    loss: str
    row: str
    value: float


CSV_HEADER = ("metric", "beside", "trajectories", "n", "approach", "loss", "row", "value")


def page_cells(
    thesis: RankingFile, listwise: RankingFile, approaches: Sequence[str], seeds: Sequence[int]
) -> list[Cell]:
    """Every value of the page: per table, approach and loss each seed's value, then the
    Mean and Span over the seeds."""
    cells = []
    for table in PAGE_TABLES:
        n = int(thesis.reference[table.split]["n"])
        for approach in approaches:
            for ranking in (thesis, listwise):
                per_seed = [ranking.values[table.key][approach][s] for s in seeds]
                mean, span = mean_span(per_seed)
                rows = [*(str(s) for s in seeds), "Mean", "Span"]
                for row, value in zip(rows, [*per_seed, mean, span], strict=True):
                    cells.append(
                        Cell(
                            table.key,
                            table.beside or "",
                            table.split,
                            n,
                            approach,
                            ranking.loss,
                            row,
                            value,
                        )
                    )
    return cells


def cells_csv(cells: Sequence[Cell]) -> str:
    """The page's CSV: one line a value (full precision; ``nan`` for an undefined one)."""
    buffer = io.StringIO()
    writer = csv.writer(buffer, lineterminator="\n")
    writer.writerow(CSV_HEADER)
    for c in cells:
        writer.writerow(
            [c.metric, c.beside, c.trajectories, c.n, c.approach, c.loss, c.row, repr(c.value)]
        )
    return buffer.getvalue()


def _display(approach: str, ndcg: bool) -> str:
    names = NDCG_COLUMN_NAMES if ndcg else NET_COLUMN_NAMES
    return names.get(approach, approach)


def _format(value: float | None, decimals: int) -> str:
    if value is None:
        return ""
    if math.isnan(value):
        return "nan"
    return f"{value:.{decimals}f}"


def _table_lines(
    table: PageTable, cells: Sequence[Cell], reference: Mapping[str, float], losses: Sequence[str]
) -> list[str]:
    """The Markdown grid of one table: the thesis table's columns, rows Mean and Span of
    each loss and the difference of the means (listwise minus thesis)."""
    approaches = list(dict.fromkeys(c.approach for c in cells if c.metric == table.key))
    lookup = {(c.approach, c.loss, c.row): c.value for c in cells if c.metric == table.key}
    decimals = TABLE_SPECS[table.beside].decimals if table.beside else {N_COLUMN: 0}
    constants: dict[str, float] = {N_COLUMN: reference["n"]}
    if table.ndcg:
        constants |= {
            "Best": reference["best"],
            "Worst": reference["worst"],
            "Random": reference["random_mean"],
        }
    header = ["Row", *constants, *(_display(a, table.ndcg) for a in approaches)]
    thesis_loss, listwise_loss = losses
    rows = []
    for loss in losses:
        for statistic in ("Mean", "Span"):
            rows.append(
                [
                    f"{statistic}, `{loss}`",
                    *(_format(v, decimals.get(k, 4)) for k, v in constants.items()),
                    *(_format(lookup[(a, loss, statistic)], 4) for a in approaches),
                ]
            )
    rows.append(
        [
            f"Mean, `{listwise_loss}` - `{thesis_loss}`",
            *("" for _ in constants),
            *(
                _format(lookup[(a, listwise_loss, "Mean")] - lookup[(a, thesis_loss, "Mean")], 4)
                for a in approaches
            ),
        ]
    )
    return markdown_table(header, rows)


def _run(ranking: RankingFile) -> str:
    p = ranking.provenance
    return ", ".join(f"{k}={p[k]}" for k in ("git_commit", "created_utc") if k in p)


def render_page(
    thesis: RankingFile, listwise: RankingFile, cells: Sequence[Cell], csv_name: str
) -> str:
    """Markdown of the extension page (every number from ``cells`` and the references)."""
    losses = (thesis.loss, listwise.loss)
    seeds = list(dict.fromkeys(c.row for c in cells if c.row not in ("Mean", "Span")))
    out = [
        "# Extension: the listwise loss on the snake's ranking half (generated)",
        "",
        "Beyond the thesis (issue 27, item 6): the thesis' approaches trained with the "
        f"listwise loss `{listwise.loss}` in place of the thesis' `{thesis.loss}`, nets only "
        "(no agents). Generated by `repro listwise-page` (stage `listwise_page` of `dvc.yaml`) "
        f"from `{thesis.path}` (the thesis' nets) and `{listwise.path}` (the listwise nets); "
        f"do not edit. Every net's value: `{csv_name}`.",
        "",
        "A listwise net of an approach and seed is trained on the thesis' net's tuples (the "
        "same demonstrations, sub-trajectories, labels and split) from the same initial "
        "weights with every other setting of `reward_net`: the loss is the only difference. "
        "The order the listwise loss reads is the approach's labels' (for the thesis' "
        "approaches eqs. 4.1a and 4.2a on the timesteps, Triplet's consistency check kept and "
        "Naive Triplet's skipped), members with equal labels unordered (docs/preference.md); "
        "over a pair Plackett-Luce is Bradley-Terry.",
        "",
        "These rows are not part of the thesis' tables, and the audit (`repro "
        "compare-tables`) does not read them. Every net counts: section 5's 1 m rule selects "
        "nets by their agents and these nets train none, so the thesis-loss rows are those "
        "of `repro/tables/unfiltered/`, not of the filtered tables.",
        "",
        f"Runs: thesis nets {_run(thesis)}; listwise nets {_run(listwise)}. Mean and Span "
        f"over the seeds {', '.join(seeds)}, as tables 5.1, 5.2, 5.5 and 5.6.",
    ]
    for table in PAGE_TABLES:
        where = f"beside {table.beside}" if table.beside else "beyond the thesis: no thesis table"
        out += ["", f"## {table.caption} ({where})", ""]
        out += _table_lines(table, cells, thesis.reference[table.split], losses)
    return "\n".join(out) + "\n"
