"""Extension pages beside the thesis' tables (beyond the thesis; never inside them)."""

from __future__ import annotations

from pathlib import Path

import typer

from snake_trex.commands._common import PARAMS_OPTION, fail


def listwise_page(
    params: Path = PARAMS_OPTION,
    thesis: Path = typer.Option(
        Path("repro/metrics/ranking.json"), help="evaluate-ranking of the thesis' nets."
    ),
    listwise: Path = typer.Option(
        Path("repro/extension/listwise/ranking.json"),
        help="evaluate-ranking --listwise of the extension's nets.",
    ),
    out: Path = typer.Option(Path("repro/extension/listwise.md"), help="The page (Markdown)."),
    csv_out: Path = typer.Option(
        Path("repro/extension/listwise.csv"), "--csv", help="Every value of the page (CSV)."
    ),
) -> None:
    """The listwise extension page (issue 27): the cells of tables 5.1, 5.2, 5.5, 5.6 and
    Kendall's τ per approach, for the thesis' loss and extension_listwise.loss."""
    from snake_trex.commands._params import listwise_or_exit, load_params_or_exit
    from snake_trex.io import FileProblem, atomic_write_text
    from snake_trex.report.listwise import (
        cells_csv,
        check_same_demonstrations,
        page_cells,
        read_ranking_file,
        render_page,
    )

    p = load_params_or_exit(params)
    listwise_params = listwise_or_exit(p, params, True)
    approaches = listwise_params.reward_net.approaches
    seeds = p.reward_net.seeds
    try:
        thesis_file = read_ranking_file(thesis, p.reward_net.loss, approaches, seeds)
        listwise_file = read_ranking_file(
            listwise, listwise_params.reward_net.loss, approaches, seeds
        )
        check_same_demonstrations(thesis_file, listwise_file)
    except FileProblem as err:
        raise fail(str(err)) from None
    cells = page_cells(thesis_file, listwise_file, approaches, seeds)
    atomic_write_text(csv_out, cells_csv(cells))
    atomic_write_text(out, render_page(thesis_file, listwise_file, cells, str(csv_out)))
    typer.echo(f"listwise page of {len(approaches)} approaches x {len(seeds)} seeds -> {out}")


def register(app: typer.Typer) -> None:
    app.command("listwise-page")(listwise_page)
