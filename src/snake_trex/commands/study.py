"""Study commands (issue 20, studies/paper_scale/): one experiment's declared criterion, and
the study table over every DVC experiment."""

from __future__ import annotations

import csv
import functools
import io
import json
import subprocess
from pathlib import Path

import typer

from snake_trex.commands._common import PARAMS_OPTION, fail, read_json, write_json

SUMMARY_NAME = "summary.json"
RELABEL_HEADER = ("variant", "agent", "round")  # the columns relabel.csv must have
PROBE_FILES = ("probe.csv", "attribution.csv")  # the probe stage's outs (probe/), if any


def _evaluation(metrics: Path, name: str) -> dict:
    payload = read_json(metrics / f"{name}.json")
    if not isinstance(payload, dict) or "protocols" not in payload:
        raise fail(f"{metrics / name}.json: not an evaluate-policy result (no 'protocols')")
    return payload


def _curve(curves: Path, name: str) -> dict:
    from snake_trex.rl.curves import read_curve

    path = curves / f"{name}.tsv"
    try:
        return read_curve(path)
    except ValueError as err:
        raise fail(str(err)) from None


def study_summary(
    params: Path = PARAMS_OPTION,
    metrics: Path = typer.Option(..., help="Directory holding policy/ and control/ results."),
    curves: Path = typer.Option(..., help="Directory holding policy/ and control/ curves."),
    out: Path = typer.Option(..., help="The experiment's summary JSON (a DVC metric)."),
    criterion: str = typer.Option(
        ..., help="The study's declared criterion (its study.yaml): walks or swims."
    ),
    demonstrations: Path | None = typer.Option(
        None, help="The roll-out's summary (its true returns by checkpoint); swims needs it."
    ),
) -> None:
    """The declared criterion over one experiment's agents, with its controls beside them.

    Agents: every approach of ``reward_net.approaches`` and agent of ``policy.agents``;
    controls: ``ground_truth_<a>`` and ``untrained_<a>`` for the same PPO seeds. Under
    ``swims`` the threshold is the best true return of the first ``data.n_train``
    demonstrations by checkpoint (``--demonstrations``).
    """
    from snake_trex.commands._params import load_params_or_exit
    from snake_trex.report.study import criterion as named_criterion

    try:
        chosen = named_criterion(criterion)
    except ValueError as err:
        raise fail(f"--criterion: {err}") from None
    if chosen.name == "swims" and demonstrations is None:
        raise fail("--demonstrations: the swims criterion needs the roll-out's summary")
    p = load_params_or_exit(params)
    from snake_trex.report.study import agent_row, experiment_summary, pooled_stat, swim_summary

    seeds = list(p.policy.agents)
    agents = {}
    for approach in p.reward_net.approaches:
        for a in seeds:
            name = f"{approach}_{a}"
            agents[name] = agent_row(
                _evaluation(metrics / "policy", name), _curve(curves / "policy", name)
            )
    truth = {}
    for a in seeds:
        name = f"ground_truth_{a}"
        truth[name] = agent_row(
            _evaluation(metrics / "control", name), _curve(curves / "control", name)
        )
    untrained = pooled_stat(_evaluation(metrics / "control", f"untrained_{a}") for a in seeds)
    if chosen.name == "swims":
        summary = swim_summary(agents, truth, untrained, _best_training_return(demonstrations, p))
    else:
        summary = experiment_summary(agents, truth, untrained, p.policy.min_distance)
    write_json(out, summary)
    typer.echo(
        f"{summary[chosen.count]} of {summary['n_agents']} agents {chosen.verb}; ground truth "
        f"{summary['gt_' + chosen.count]} of {summary['gt_n_agents']} -> {out}"
    )


def _best_training_return(path: Path, p) -> float:  # type: ignore[no-untyped-def]
    """The best true return of the training demonstrations (the first ``data.n_train``
    by checkpoint) in the roll-out's summary ``path``; exit 2 naming a bad file."""
    from snake_trex.report.calibration_summary import demonstration_summary

    payload = read_json(path)
    try:
        return demonstration_summary(
            payload["return"], p.data.n_train, payload["timestep"]
        ).train_best
    except (KeyError, TypeError, ValueError) as err:
        raise fail(f"{path}: not a roll-out's summary with returns and timesteps ({err})") from None


def study_table(
    study: Path = typer.Option(..., help="The study's declaration (study.yaml)."),
    exp_json: Path = typer.Option(..., help="Output of `dvc exp show --json` for the study."),
    out_dir: Path = typer.Option(
        ..., help="Directory for study.md, study.csv, agents.csv, protocols.csv."
    ),
    previous: Path | None = typer.Option(
        None,
        help="An earlier session's --out-dir of this study (experiments.json, relabel.csv, "
        "curves/, <variant>/): variants with no result in --exp-json are carried from it.",
    ),
) -> None:
    """The study table: every declared variant in the declared order, the losers included.

    Each finished experiment's learning curves are kept in ``curves/<variant>/`` beside
    the table, and its probe stage's tables (if the pipeline has one) in ``<variant>/``,
    so that a later session on another machine (DVC's experiment refs stay in the clone
    that ran them) can carry the variant with ``--previous``. Everything is read and
    checked first; on bad input the command exits 2 naming the file and writes nothing.
    """
    from snake_trex.io import YamlError, atomic_write_text, read_yaml
    from snake_trex.report.study import (
        PROTOCOL_COLUMNS,
        RELABEL_COLUMNS,
        agent_rows,
        carry_records,
        criterion,
        experiment_records,
        markdown_table,
        noise_demonstration_summary,
        noise_return_summary,
        normalised_iqm,
        protocol_rows,
        provenance_note,
        record_demonstrations,
        relabel_rows,
        study_rows,
        with_statistics,
    )

    try:
        declaration = read_yaml(study, mapping=True)
    except YamlError as err:
        raise fail(str(err)) from None
    variants = declaration.get("variants")
    if not isinstance(variants, dict) or not variants:
        raise fail(f"{study}: 'variants' must be a non-empty mapping")
    try:
        chosen = criterion(declaration.get("criterion"))
        if "statistics" in declaration:  # the IQM beside any criterion's count (study 5)
            chosen = with_statistics(chosen)
        stats = _statistics(declaration) if chosen.normalised_iqm else None
    except ValueError as err:
        raise fail(f"{study}: {err}") from None
    shown = read_json(exp_json)
    if not isinstance(shown, list):
        raise fail(f"{exp_json}: not the output of `dvc exp show --json` (a list)")
    base = study.parent.name
    records = experiment_records(shown, f"{base}/params.yaml", f"{base}/metrics/{SUMMARY_NAME}")
    earlier = _previous_table(previous) if previous is not None else ({}, [])
    for name, record in records.items():
        if record.get("summary") is not None:  # finished here or pulled: its files must be there
            _check_experiment_files(study.parent, name, record)
        demos = _at_rev(study.parent, record.get("rev"), "metrics/demonstrations.json")
        if demos is not None and record["params"] and chosen.snake_demonstrations:
            try:
                record["demonstrations"] = record_demonstrations(record, demos)
            except (KeyError, TypeError, ValueError) as err:
                raise fail(f"{record['rev']}: metrics/demonstrations.json: {err}") from None
        mode = ((record.get("params") or {}).get("reward_net") or {}).get("demonstrations")
        noise = "metrics/noise_demonstrations.json"
        if mode in ("noise", "mixed") and (rollouts := _at_rev(study.parent, record["rev"], noise)):
            try:  # what R̂ was trained on beside (mixed) or instead of (noise) the checkpoints
                record["demonstrations"] = {
                    **(record.get("demonstrations") or {}),
                    **(
                        noise_demonstration_summary(
                            rollouts["noise"], rollouts["distance"], rollouts["power_reward"]
                        )
                        if chosen.snake_demonstrations
                        else noise_return_summary(rollouts["noise"], rollouts["return"])
                    ),
                }
            except (KeyError, TypeError, ValueError) as err:
                raise fail(f"{record['rev']}: {noise}: {err}") from None
    records = carry_records(records, earlier[0], variants)
    for record in records.values():  # an older record: its experiment's parent, if git has it
        if record.get("baseline") is None and record.get("summary") is not None:
            record["baseline"] = _parent(study.parent, record.get("rev"))
    rows = study_rows(variants, records, chosen.count)
    if stats is not None:  # the IQM of the normalised score beside the count
        for row in rows:
            if row["status"] == "done":
                row.update(normalised_iqm(records[row["variant"]]["summary"], *stats))
    agents = agent_rows(records, variants)
    columns = ["rank", *chosen.csv_columns]
    done_commits = {r["variant"]: records[r["variant"]].get("baseline") for r in rows
                    if r["status"] == "done"}  # fmt: skip
    table = provenance_note(done_commits) + "\n\n" + markdown_table(rows, chosen.markdown_columns)
    if chosen.note is not None:
        n = max((int(r.get("n_agents") or 0) for r in rows), default=0)
        table += "\n" + chosen.note(n) + "\n"
    texts = {
        "study.csv": _csv(rows, columns),
        "agents.csv": _csv(agents, _columns(agents)),
        "protocols.csv": _csv(protocol_rows(records, variants), list(PROTOCOL_COLUMNS)),
        "study.md": table,
        "experiments.json": json.dumps(records, indent=2, sort_keys=True) + "\n",
    }
    done = [r["variant"] for r in rows if r["status"] == "done"]
    relabel = []
    for variant in done:
        record = records[variant]
        if record.get("carried"):
            relabel += [row for row in earlier[1] if row.get("variant") == variant]
            continue
        for agent in (record.get("summary") or {}).get("agents", {}):
            metrics = _at_rev(study.parent, record.get("rev"), f"metrics/policy/{agent}.json")
            relabel += relabel_rows(variant, agent, metrics or {})
    if relabel:
        texts["relabel.csv"] = _csv(relabel, list(RELABEL_COLUMNS))
    curve_texts = {
        variant: (
            _stored_curves(previous / "curves" / variant)
            if records[variant].get("carried") and previous is not None
            else _curve_texts_at_rev(study.parent, records[variant])
        )
        for variant in done
    }
    curves = {v: _parse_curves(v, t) for v, t in curve_texts.items() if t}
    for variant, named in curve_texts.items():
        for name, text in named.items():
            texts[f"curves/{variant}/{name}.tsv"] = text
    for variant in done:  # the probe stage's tables, where the study's pipeline has one
        for name in PROBE_FILES:
            if records[variant].get("carried"):
                kept = previous / variant / name if previous is not None else None
                text = _read_kept(kept) if kept and kept.is_file() else None
            else:
                text = _text_at_rev(study.parent, records[variant].get("rev"), f"probe/{name}")
            if text is not None:
                texts[f"{variant}/{name}"] = text
    for name, text in texts.items():
        atomic_write_text(out_dir / name, text)
    if curves:
        from snake_trex.report.figures import figure_study_curves

        figure_study_curves(curves, out_dir / "curves.png")
    carried = [v for v in done if records[v].get("carried")]
    note = f" ({len(carried)} carried from {previous}: {', '.join(carried)})" if carried else ""
    typer.echo(f"{len(done)} of {len(rows)} variants have results{note} -> {out_dir}")


def _statistics(declaration: dict) -> tuple[int, float, int]:
    """The bootstrap's ``statistics`` of a study.yaml (bootstrap_reps, confidence, seed);
    ValueError naming a missing or bad key."""
    from snake_trex.evaluation.intervals import check_settings

    stats = declaration.get("statistics")
    keys = ("bootstrap_reps", "confidence", "seed")
    if not isinstance(stats, dict) or set(stats) != set(keys):
        raise ValueError(f"'statistics' must be a mapping of exactly {', '.join(keys)}")
    reps, confidence, seed = (stats[k] for k in keys)
    check_settings(reps, confidence, seed)
    return reps, confidence, seed


def _check_experiment_files(study_dir: Path, name: str, record: dict) -> None:
    """Exit 2 naming the first file a finished experiment's commit lacks: the roll-out's
    summary and every agent's and ground-truth control's metrics and curve (a pulled
    experiment whose git objects did not all arrive, or a commit of another study)."""
    summary = record["summary"]
    if not isinstance(summary, dict):
        raise fail(f"variant {name}: its summary metrics are not a mapping")
    agents = [f"policy/{a}" for a in summary.get("agents", {})]
    agents += [f"control/{a}" for a in summary.get("ground_truth", {})]
    files = ["metrics/demonstrations.json"]
    files += [f"{kind}/{agent}.{ext}" for agent in agents
              for kind, ext in (("metrics", "json"), ("curves", "tsv"))]  # fmt: skip
    rev = record.get("rev")
    for file in files:
        if _text_at_rev(study_dir, rev, file) is None:
            at = f"experiment {rev[:7]}" if rev else "an experiment without a commit"
            raise fail(f"variant {name} ({at}): {file} is missing from its commit")


def _previous_table(previous: Path) -> tuple[dict, list[dict]]:
    """An earlier study table's records (``experiments.json``) and relabelling rounds
    (``relabel.csv``, empty where it has none); exit 2 naming a bad file."""
    records = read_json(previous / "experiments.json")
    if not isinstance(records, dict) or not all(isinstance(r, dict) for r in records.values()):
        raise fail(f"{previous / 'experiments.json'}: not a study table's experiments.json")
    path = previous / "relabel.csv"
    if not path.is_file():
        return records, []
    try:
        with path.open(encoding="utf-8", newline="") as handle:
            rows = list(csv.DictReader(handle))
    except (OSError, UnicodeDecodeError, csv.Error) as err:
        raise fail(f"{path}: cannot read relabelling rounds ({err})") from None
    if rows and not set(RELABEL_HEADER) <= set(rows[0]):
        raise fail(f"{path}: not a study table's relabel.csv")
    return records, rows


@functools.cache
def _git_prefix(study_dir: Path) -> str | None:
    """The study directory's path inside its git repository (``git rev-parse``), once."""
    try:
        return subprocess.run(
            ["git", "rev-parse", "--show-prefix"], cwd=study_dir, capture_output=True,
            text=True, check=True,
        ).stdout.strip()  # fmt: skip
    except (OSError, subprocess.CalledProcessError):
        return None


def _text_at_rev(study_dir: Path, rev: str | None, name: str) -> str | None:
    """File ``name`` of the study directory as committed in experiment ``rev`` (DVC
    commits each experiment's metrics and curves to git), or None where git has none."""
    top = _git_prefix(study_dir)
    if not rev or top is None:
        return None
    try:
        return subprocess.run(
            ["git", "show", f"{rev}:{top}{name}"], cwd=study_dir, capture_output=True,
            text=True, check=True,
        ).stdout  # fmt: skip
    except (OSError, subprocess.CalledProcessError):
        return None


def _parent(study_dir: Path, rev: str | None) -> str | None:
    """The commit experiment ``rev`` was made from (its parent: DVC commits an experiment
    on top of its baseline), or None where git does not have ``rev``."""
    if not rev or _git_prefix(study_dir) is None:
        return None
    try:
        return subprocess.run(
            ["git", "rev-parse", "--verify", "--quiet", f"{rev}^1"], cwd=study_dir,
            capture_output=True, text=True, check=True,
        ).stdout.strip() or None  # fmt: skip
    except (OSError, subprocess.CalledProcessError):
        return None


def _at_rev(study_dir: Path, rev: str | None, name: str) -> dict | None:
    text = _text_at_rev(study_dir, rev, name)
    try:
        return None if text is None else json.loads(text)
    except json.JSONDecodeError:
        return None


def _curve_texts_at_rev(study_dir: Path, record: dict) -> dict[str, str]:
    """Every agent's and ground-truth control's learning curve (TSV text) of a finished
    experiment, by agent or control name."""
    names = [f"policy/{n}" for n in (record.get("summary") or {}).get("agents", {})]
    names += [f"control/{n}" for n in (record.get("summary") or {}).get("ground_truth", {})]
    texts = {}
    for name in names:
        text = _text_at_rev(study_dir, record.get("rev"), f"curves/{name}.tsv")
        if text is not None:
            texts[name.split("/", 1)[1]] = text
    return texts


def _stored_curves(directory: Path) -> dict[str, str]:
    """The curves an earlier study table kept for one variant (``curves/<variant>/``)."""
    if not directory.is_dir():
        return {}
    try:
        return {
            path.stem: path.read_text(encoding="utf-8") for path in sorted(directory.glob("*.tsv"))
        }
    except (OSError, UnicodeDecodeError) as err:
        raise fail(f"{directory}: cannot read learning curves ({err})") from None


def _read_kept(path: Path) -> str:
    """A probe table an earlier study table kept; exit 2 naming it if it cannot be read."""
    try:
        return path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise fail(f"{path}: cannot read a kept probe table ({err})") from None


def _parse_curves(variant: str, texts: dict[str, str]) -> dict:
    """Learning curves (:func:`snake_trex.rl.curves.read_curve`) from their TSV texts."""
    import tempfile

    from snake_trex.rl.curves import read_curve

    curves = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name, text in texts.items():
            path = Path(tmp) / f"{name}.tsv"
            path.write_text(text, encoding="utf-8")
            try:
                curves[name] = read_curve(path)
            except ValueError as err:
                raise fail(f"{variant}: curves/{name}.tsv: {str(err).split(': ', 1)[-1]}") from None
    return curves


def _columns(rows: list[dict]) -> list[str]:
    seen: dict[str, None] = {}
    for r in rows:
        seen.update(dict.fromkeys(r))
    return list(seen)


def _csv(rows: list[dict], columns: list[str]) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue()


def _share(direction: str, study: Path, git_remote: str, variants: list[str], rev: str,
           dvc_remote: str | None, stage_b: bool) -> None:  # fmt: skip
    """``study-push`` / ``study-pull``: the declared variants' experiments through DVC."""
    from snake_trex.io import YamlError, read_yaml
    from snake_trex.pipeline.study_share import ShareError, choose, experiment_names, share

    try:
        declaration = read_yaml(study, mapping=True)
    except YamlError as err:
        raise fail(str(err)) from None
    declared = declaration.get("variants")
    if not isinstance(declared, dict) or not declared:
        raise fail(f"{study}: 'variants' must be a non-empty mapping")
    try:
        names = experiment_names(choose(list(declared), variants), stage_b)
        done = share(direction, git_remote, names, rev, Path.cwd(), dvc_remote,
                     strict=bool(variants))  # fmt: skip
    except ShareError as err:
        raise fail(str(err)) from None
    verb = "pushed to" if direction == "push" else "pulled from"
    note = f"; not run yet: {', '.join(done.absent)}" if done.absent else ""
    moved = ", ".join(done.moved)
    typer.echo(f"{len(done.moved)} experiment(s) {verb} {git_remote}: {moved}{note}")


STUDY_OPTION = typer.Option(..., help="The study's declaration (study.yaml).")
GIT_REMOTE_OPTION = typer.Option(..., "--git-remote", help="Git remote name or URL.")
VARIANTS_ARGUMENT = typer.Argument(None, help="Declared variants (default: every one).")
REV_OPTION = typer.Option("HEAD", help="The baseline commit the experiments were run from.")
DVC_REMOTE_OPTION = typer.Option(None, "--dvc-remote", help="DVC remote (default: the default).")
STAGE_B_OPTION = typer.Option(False, "--stage-b", help="The stage-B experiments (<variant>-b).")


def study_push(
    study: Path = STUDY_OPTION,
    git_remote: str = GIT_REMOTE_OPTION,
    variants: list[str] | None = VARIANTS_ARGUMENT,
    rev: str = REV_OPTION,
    dvc_remote: str | None = DVC_REMOTE_OPTION,
    stage_b: bool = STAGE_B_OPTION,
) -> None:
    """Push this clone's experiments of a study (``dvc exp push --run-cache``): the git
    refs to ``--git-remote``, their outputs and run-cache to the DVC remote."""
    _share("push", study, git_remote, variants or [], rev, dvc_remote, stage_b)


def study_pull(
    study: Path = STUDY_OPTION,
    git_remote: str = GIT_REMOTE_OPTION,
    variants: list[str] | None = VARIANTS_ARGUMENT,
    rev: str = REV_OPTION,
    dvc_remote: str | None = DVC_REMOTE_OPTION,
    stage_b: bool = STAGE_B_OPTION,
) -> None:
    """Pull a study's experiments that other machines pushed (``dvc exp pull
    --run-cache``), so that ``dvc exp show`` and ``repro study-table`` read them here."""
    _share("pull", study, git_remote, variants or [], rev, dvc_remote, stage_b)


def study_prewarm(
    study: Path = typer.Option(..., help="The study's declaration (studies/<study>/study.yaml)."),
    variants: list[str] = typer.Argument(
        None, help="The declared variants to run, in order (default: every one)."
    ),
    stage_b: bool = typer.Option(False, "--stage-b", help="With the declaration's stage B keys."),
    jobs: int = typer.Option(2, "--jobs", "-j", min=1, help="Stages to run at once (cores)."),
    logs: Path = typer.Option(
        Path("prewarm"), help="Per-variant stage logs and timing (relative to the study)."
    ),
) -> None:
    """Run each variant's stages --jobs at a time into DVC's run-cache, for its queued
    experiment to restore.

    DVC's queue runs one experiment at a time (more workers fail experiments:
    treeverse/dvc#10673) and an experiment its stages one by one; this runs a variant's
    stages as ``repro run-pipeline`` does, in the workspace, with the study's params.yaml
    set to the variant's keys as ``dvc exp run -S`` sets them, and restores params.yaml's
    bytes afterwards (also when a stage fails or a signal stops it). The workspace's study
    outputs are the last variant's afterwards. Then ``queue_variants.py`` and
    ``dvc queue start --jobs 1`` record the experiments from the run-cache.
    """
    import yaml

    from snake_trex.commands.pipeline import run_stages
    from snake_trex.pipeline.study_queue import experiment_name, variant_settings, with_settings

    study_dir = study.parent
    params_path = study_dir / "params.yaml"
    try:
        declaration = yaml.safe_load(study.read_text(encoding="utf-8"))
        settings = variant_settings(declaration, variants or [], stage_b)
        original = params_path.read_bytes()
        params = yaml.safe_load(original)
    except (OSError, yaml.YAMLError, ValueError, KeyError, TypeError) as err:
        raise fail(f"--study: {study}: {err}") from None
    if not (study_dir / "dvc.yaml").is_file():
        raise fail(f"--study: {study_dir} holds no dvc.yaml")
    for name, keys in settings.items():
        typer.echo(f"variant {name}: {', '.join(f'{k}={v}' for k, v in keys.items()) or 'base'}")
        params_path.write_text(yaml.safe_dump(with_settings(params, keys), sort_keys=False))
        run_logs = logs / experiment_name(name, stage_b)
        try:
            run_stages(study_dir, jobs, run_logs / "timing.json", run_logs, [])
        finally:
            params_path.write_bytes(original)


def register(app: typer.Typer) -> None:
    app.command("study-summary")(study_summary)
    app.command("study-table")(study_table)
    app.command("study-push")(study_push)
    app.command("study-pull")(study_pull)
    app.command("study-prewarm")(study_prewarm)
