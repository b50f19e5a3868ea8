"""Report stage commands: the thesis' tables and figures from the pipeline's metrics."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from snake_trex.commands._common import PARAMS_OPTION, fail, read_json, write_json

RANKING_OPTION = typer.Option(Path("repro/metrics/ranking.json"), help="evaluate-ranking output.")
POLICY_OPTION = typer.Option(Path("repro/metrics/policy"), help="evaluate-policy outputs.")
DEMOS_OPTION = typer.Option(Path("repro/metrics/demonstrations.json"), help="rollout summary.")


def _inputs(params: Path, ranking: Path, policy: Path, demos: Path):  # type: ignore[no-untyped-def]
    from snake_trex.commands._params import load_params_or_exit
    from snake_trex.evaluation.selection import AgentResult, select
    from snake_trex.report.builders import DemonstrationStats

    p = load_params_or_exit(params)
    ranking_data = read_json(ranking)
    agents: dict[str, dict[int, AgentResult]] = {}
    for approach in p.reward_net.approaches:
        for agent in p.policy.agents:
            d = read_json(policy / f"{approach}_{agent}.json")
            agents.setdefault(approach, {})[agent] = AgentResult(
                approach=approach,
                agent=agent,
                net_seed=int(d["net_seed"]),
                distance=float(d["distance"]),
                power_reward=float(d["power_reward"]),
                ground_truth_return=float(d["ground_truth_return"]),
            )
    demo_stats = DemonstrationStats.from_summary(read_json(demos), p.data.n_train)
    seeds = {a: list(p.reward_net.seeds) for a in p.reward_net.approaches}
    selection = select(agents, seeds, p.policy.min_distance)
    return ranking_data, agents, demo_stats, selection


def make_tables(
    params: Path = PARAMS_OPTION,
    ranking: Path = RANKING_OPTION,
    policy: Path = POLICY_OPTION,
    demonstrations: Path = DEMOS_OPTION,
    out: Path = typer.Option(Path("repro/tables"), help="Directory of regenerated tables."),
) -> None:
    """Tables 5.1-5.6 and A.4-A.7 (filtered as section 5; unfiltered in ``<out>/unfiltered``)."""
    start = time.perf_counter()
    from snake_trex.pipeline.provenance import collect_provenance, write_provenance
    from snake_trex.report.builders import build_all_tables
    from snake_trex.report.tables import write_table

    ranking_data, agents, demos, selection = _inputs(params, ranking, policy, demonstrations)
    outputs = {
        out: build_all_tables(ranking_data, agents, demos, selection),
        out / "unfiltered": build_all_tables(ranking_data, agents, demos, None),
    }
    provenance = collect_provenance(params, "tables", time.perf_counter() - start)
    for directory, tables in outputs.items():
        directory.mkdir(parents=True, exist_ok=True)
        for table in tables:
            write_table(
                table, directory / f"{table.name}.csv", directory / f"{table.name}.md", provenance
            )
    write_json(out / "selection.json", selection.summary())
    write_provenance(out / "provenance.json", provenance)
    s = selection.summary()
    typer.echo(
        f"tables -> {out}; selection (>= min_distance) removed {s['n_removed_agents']} agents "
        f"and {s['n_removed_nets']} reward nets"
    )


def make_figures(
    params: Path = PARAMS_OPTION,
    ranking: Path = RANKING_OPTION,
    policy: Path = POLICY_OPTION,
    demonstrations: Path = DEMOS_OPTION,
    curves: Path = typer.Option(Path("repro/curves"), help="Learning curves (policy/, control/)."),
    probe: Path = typer.Option(Path("repro/probe/probe.csv"), help="Reward-probe table."),
    out: Path = typer.Option(Path("repro/figures"), help="Directory of regenerated figures."),
) -> None:
    """Figures 5.2, 5.4, 5.5, the learning curves and the reward probe as PNG."""
    from snake_trex.commands._params import load_params_or_exit

    start = time.perf_counter()
    import csv

    from snake_trex.pipeline.provenance import collect_provenance, write_provenance
    from snake_trex.report.figures import (
        figure_learning_curves,
        figure_reward_probe,
        write_figure_index,
        write_figures,
    )
    from snake_trex.rl.curves import read_curve

    p = load_params_or_exit(params)
    ranking_data, agents, demos, _ = _inputs(params, ranking, policy, demonstrations)

    def curve(path: Path):  # type: ignore[no-untyped-def]
        try:
            return read_curve(path)
        except ValueError as err:
            raise fail(str(err)) from None

    controls = {
        kind: curve(curves / "control" / f"{kind}.tsv")
        for kind in p.controls.kinds
        if kind == "ground_truth"
    }
    paths = write_figures(ranking_data, agents, demos, out)
    for approach in p.reward_net.approaches:
        runs = {
            f"{approach}_{a}": curve(curves / "policy" / f"{approach}_{a}.tsv")
            for a in p.policy.agents
        }
        paths.append(out / f"curves_{approach}.png")
        figure_learning_curves(runs, controls, approach, paths[-1])
    try:
        rows = [
            {**r, "g_hat": float(r["g_hat"]), "distance": float(r["distance"])}
            for r in csv.DictReader(probe.open())
        ]
    except (OSError, KeyError, ValueError) as err:
        raise fail(f"{probe}: cannot read the reward probe ({err})") from None
    paths.append(out / "reward_probe.png")
    figure_reward_probe(rows, paths[-1])
    write_figure_index(out, paths)
    write_provenance(
        out / "provenance.json", collect_provenance(params, "figures", time.perf_counter() - start)
    )
    typer.echo(f"{len(paths)} figures -> {out}")


def results_page(
    tables: Path = typer.Option(Path("repro/tables"), help="Regenerated tables."),
    paper_dir: Path = typer.Option(Path("paper_tables"), help="The thesis' tables as printed."),
    reports: list[Path] = typer.Option(
        [Path("repro/comparison.md"), Path("repro/comparison_unfiltered.md")],
        "--report",
        help="Audit reports whose verdict line the page quotes.",
    ),
    out: Path = typer.Option(Path("repro/results.md"), help="The results page (Markdown)."),
) -> None:
    """The results page: regenerated tables beside the printed ones, and the verdicts."""
    from snake_trex.audit.results import InputError, find_provenance, load_table_dir
    from snake_trex.io import atomic_write_text
    from snake_trex.report.results_page import read_report, render_results_page

    try:
        regenerated = load_table_dir(tables, "regenerated tables")
        unfiltered = load_table_dir(tables / "unfiltered", "unfiltered tables")
        printed = load_table_dir(paper_dir, "paper tables")
        provenance, _ = find_provenance(tables)
        texts = [(path.name, read_report(path)) for path in reports]
    except (InputError, ValueError) as err:
        raise fail(str(err)) from None
    text = render_results_page(regenerated, unfiltered, printed, texts, provenance or {})
    atomic_write_text(out, text)
    typer.echo(f"results page -> {out}")


def readme_results(
    readme: Path = typer.Option(Path("README.md"), help="The README with generated blocks."),
    controls: Path = typer.Option(Path("repro/controls.md"), help="The controls audit's page."),
    comparison: Path = typer.Option(
        Path("repro/comparison.md"), help="The comparison page under section 5's 1 m filter."
    ),
    comparison_unfiltered: Path = typer.Option(
        Path("repro/comparison_unfiltered.md"), help="The comparison page on all nets and agents."
    ),
    swimmer_summary: Path = typer.Option(
        Path("calibration/results/swimmer/summary.json"),
        help="The calibration's Swimmer-v5 summary (stage results).",
    ),
    swimmer_study: Path = typer.Option(
        Path("studies/swimmer/results"), help="Study 4's table (study.csv, experiments.json)."
    ),
    snake_study: Path = typer.Option(
        Path("studies/swimmer_on_snake/results"),
        help="Study 5's table (study.csv, experiments.json).",
    ),
    check: bool = typer.Option(
        False, "--check", help="Write nothing; exit 1 if the README's blocks are stale."
    ),
) -> None:
    """The README's generated sentences (snake_trex.report.readme): section 5's 1 m rule,
    measured, from the controls audit's page, the audit's verdicts from both comparison
    pages, and Swimmer-v5's answer (issue 28) from the calibration's Swimmer summary and
    the tables of studies 4 and 5; not a stage (the README is no stage's out)."""
    from snake_trex.io import atomic_write_text
    from snake_trex.report.readme import (
        comparison_verdict,
        selection_sentence,
        standing_sentence,
        swimmer_sentence,
        with_block,
    )
    from snake_trex.report.results_page import read_report

    pages: dict[Path, str] = {}
    try:
        for page in (controls, comparison_unfiltered, comparison):
            pages[page] = read_report(page)
        text = readme.read_text(encoding="utf-8")
    except (OSError, ValueError) as err:
        raise fail(str(err)) from None
    try:
        selection = selection_sentence(pages[controls])
    except ValueError as err:
        raise fail(f"{controls}: {err}") from None
    verdicts = {}
    for page in (comparison_unfiltered, comparison):
        try:
            verdicts[page] = comparison_verdict(pages[page])
        except ValueError as err:
            raise fail(f"{page}: {err}") from None
    standing = standing_sentence(verdicts[comparison_unfiltered], verdicts[comparison])
    calibration = read_json(swimmer_summary)
    swimmer_rows, swimmer_commits = _study_table(swimmer_study)
    snake_rows, snake_commits = _study_table(snake_study)
    try:
        swimmer = swimmer_sentence(
            calibration, swimmer_rows, swimmer_commits, snake_rows, snake_commits
        )
    except (KeyError, TypeError, ValueError, AttributeError) as err:
        raise fail(
            f"{swimmer_summary}, {swimmer_study} or {snake_study}: not a summary and study "
            f"tables of this code ({type(err).__name__}: {err})"
        ) from None
    try:
        updated = with_block(with_block(text, "selection", selection), "standing", standing)
        updated = with_block(updated, "swimmer", swimmer)
    except ValueError as err:
        raise fail(f"{readme}: {err}") from None
    sources = (
        f"{controls}, {comparison_unfiltered}, {comparison}, {swimmer_summary}, "
        f"{swimmer_study} and {snake_study}"
    )
    if check:
        if updated != text:
            typer.echo(f"{readme}: its generated blocks differ from {sources}", err=True)
            raise typer.Exit(1)
        typer.echo(f"{readme}: up to date with {sources}")
        return
    if updated != text:
        atomic_write_text(readme, updated)
    typer.echo(f"{readme}: selection, standing and swimmer blocks from {sources}")


def _study_table(results: Path) -> tuple[list[dict[str, str]], list[str | None]]:
    """A study's ``study.csv`` rows and the commits its finished variants ran at
    (``experiments.json``'s ``baseline``); exit 2 naming the file that is missing or bad."""
    import csv

    table = results / "study.csv"
    try:
        with table.open(encoding="utf-8", newline="") as handle:
            rows = list(csv.DictReader(handle))
    except OSError as err:
        raise fail(f"{table}: not readable ({err.strerror or err})") from None
    except (UnicodeDecodeError, csv.Error) as err:
        raise fail(f"{table}: not a study table ({err})") from None
    if not rows or not {"variant", "status", "rank"} <= set(rows[0]):
        raise fail(f"{table}: not a study table (needs rows with variant, status and rank)")
    records = read_json(results / "experiments.json")
    if not isinstance(records, dict):
        raise fail(f"{results / 'experiments.json'}: not a mapping of variants")
    done = {r["variant"] for r in rows if r["status"] == "done"}
    commits = [r.get("baseline") if isinstance(r := records.get(v), dict) else None
               for v in sorted(done)]  # fmt: skip
    return rows, commits


def register(app: typer.Typer) -> None:
    app.command("results-page")(results_page)
    app.command("readme-results")(readme_results)
    app.command("make-tables")(make_tables)
    app.command("make-figures")(make_figures)
