"""Evaluation stage commands: the reward probe and the agents beside the controls (docs/rl.md)."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from snake_trex.commands._common import DEMOS_OPTION, PARAMS_OPTION, fail, read_json, setup_logging


def probe(
    params: Path = PARAMS_OPTION,
    demonstrations: Path = DEMOS_OPTION,
    reward_dir: Path = typer.Option(Path("models/reward"), help="Directory of reward nets."),
    policy_dir: Path = typer.Option(
        Path("models/policy"), help="Agents to probe with their own episode."
    ),
    skip_agents: bool = typer.Option(
        False, "--skip-agents", help="Probe the fixed behaviours only; --policy-dir is not read."
    ),
    out: Path = typer.Option(Path("repro/probe/probe.csv"), help="Probe table (CSV)."),
    attribution: Path | None = typer.Option(
        None, help="Also attribute every net's r̂ to the input groups, per behaviour (CSV)."
    ),
) -> None:
    """Score fixed behaviours and every agent's own episode with every reward net.

    With --attribution, every net's r̂ on each behaviour's states is attributed to the
    snake's input groups by occlusion (snake_trex.evaluation.attribution).
    """
    from snake_trex.commands._demonstrations import load_split_or_exit
    from snake_trex.commands._params import load_params_or_exit

    start = time.perf_counter()
    setup_logging()
    p = load_params_or_exit(params)
    import math

    import torch

    from snake_trex.envs.snake import PlanarSnakeEnv
    from snake_trex.evaluation.probe import (
        demonstration_groups,
        fixed_behaviours,
        format_probe,
        probe_rows,
    )
    from snake_trex.io import atomic_write_text
    from snake_trex.preference.prefnet import PrefNetFileError, load_prefnet, predict_returns
    from snake_trex.rl.actor import NumpyGaussianActor
    from snake_trex.rl.checkpoints import CheckpointFileError, list_checkpoints, load_checkpoint
    from snake_trex.rl.policy import evaluation_episode
    from snake_trex.rl.rollout import RolloutSettings

    torch.set_num_threads(1)
    inputs = p.reward_net.inputs
    train, _ = load_split_or_exit(demonstrations, p.data.n_train, p.data.n_test, p.env.task, inputs)
    try:
        env = PlanarSnakeEnv(**p.env.snake_kwargs())
    except ValueError as err:
        raise fail(f"{params}: {err}: the probe's fixed behaviours are the snake's") from None
    sizes = {"obs_dim": env.observation_space.shape[0], "action_dim": env.action_space.shape[0]}
    nets = {}
    for approach in p.reward_net.approaches:
        for seed in p.reward_net.seeds:
            path = reward_dir / f"{approach}_{seed}.pt"
            try:
                nets[f"{approach}_{seed}"] = load_prefnet(path, inputs=inputs, **sizes)
            except PrefNetFileError as err:
                raise fail(str(err)) from None
    r = p.rollout
    behaviours = {
        name: [t]
        for name, t in fixed_behaviours(
            env, r.steps, r.target_velocity, math.exp(p.policy.log_std_init), r.seed
        ).items()
    }
    behaviours.update(demonstration_groups(train))
    if not skip_agents:
        settings = RolloutSettings(r.steps, r.target_velocity, True, r.seed)
        for approach in p.reward_net.approaches:
            for agent in p.policy.agents:
                directory = policy_dir / f"{approach}_{agent}"
                try:
                    ckpts = list_checkpoints(directory)
                    if len(ckpts) != 1:
                        raise fail(f"{directory}: expected one trained agent, found {len(ckpts)}")
                    model, vec_normalize = load_checkpoint(ckpts[0])
                except (FileNotFoundError, CheckpointFileError) as err:
                    raise fail(str(err)) from None
                actor = NumpyGaussianActor.from_sb3(model, vec_normalize)
                seed = p.policy.evaluation_seeds[0]
                traj, _ = evaluation_episode(actor, env, settings, ckpts[0].timestep, seed)
                behaviours[f"agent:{approach}_{agent}"] = [traj]
    scorers = {
        name: (lambda trajs, net=net: predict_returns(net, trajs)) for name, net in nets.items()
    }
    rows = probe_rows(scorers, behaviours)
    attributions: dict = {}  # (net, behaviour) -> attribution, with --attribution only
    if attribution is not None:
        import numpy as np

        from snake_trex.evaluation.attribution import (
            SNAKE_GROUPS,
            attribute,
            format_attribution,
            reference,
        )
        from snake_trex.preference.prefnet import predict_state_rewards
        from snake_trex.preference.reward_inputs import expand_groups, trajectory_inputs

        for name, net in nets.items():
            groups = expand_groups(net.layout, SNAKE_GROUPS)  # the net's own inputs

            def steps(trajs, net=net):  # type: ignore[no-untyped-def]
                return np.concatenate([trajectory_inputs(t, net.layout) for t in trajs])

            score = lambda s, net=net: predict_state_rewards(net, s)  # noqa: E731
            demo_states = steps(train)
            ref = reference(score, demo_states, groups)  # once per net, not per behaviour
            attributions[(name, "demonstrations")] = attribute(
                score, demo_states, ref, groups, on_demonstrations=True
            )
            for behaviour, trajs in behaviours.items():
                if not behaviour.startswith("demo"):
                    attributions[(name, behaviour)] = attribute(score, steps(trajs), ref, groups)
    atomic_write_text(out, format_probe(rows))
    if attribution is not None:
        atomic_write_text(attribution, format_attribution(attributions))
    typer.echo(
        f"probe: {len(nets)} nets x {len(behaviours)} behaviours -> {out} "
        f"({time.perf_counter() - start:.0f} s)"
    )


def _stats(summary: dict) -> dict:  # type: ignore[type-arg]
    from snake_trex.evaluation.controls import Stat

    return {
        q: Stat(float(summary[f"{q}_mean"]), float(summary[f"{q}_std"]))
        for q in ("distance", "power_reward", "ground_truth_return")
    }


def audit_controls(
    params: Path = PARAMS_OPTION,
    policy: Path = typer.Option(Path("repro/metrics/policy"), help="evaluate-policy outputs."),
    control: Path = typer.Option(Path("repro/metrics/control"), help="Controls' evaluations."),
    paper_dir: Path = typer.Option(Path("paper_tables"), help="The thesis' tables as printed."),
    out: Path = typer.Option(Path("repro/controls.md"), help="Report (Markdown)."),
    protocols: Path | None = typer.Option(
        None, help="Study 2's protocols.csv: which protocol and std the printed rows fit."
    ),
) -> None:
    """Set the printed and regenerated agent results beside the untrained controls, and
    measure section 5's 1 m rule: per approach and protocol the agents passing it, the
    pass rate's Wilson interval and the agents to train to print the thesis' count."""
    from snake_trex.commands._params import load_params_or_exit

    setup_logging()
    p = load_params_or_exit(params)
    if p.selection is None:
        raise fail(f"{params}: selection: the controls audit measures the snake's 1 m rule")
    import csv

    from snake_trex.evaluation.controls import QUANTITIES, control_rows, render_controls
    from snake_trex.evaluation.selection import pass_rates, render_selection, selection_summary
    from snake_trex.io import atomic_write_text
    from snake_trex.report.tables import NET_COLUMN_NAMES

    controls = {}
    for kind in p.controls.kinds:
        d = read_json(control / f"{kind}.json")
        controls[kind] = {k: _stats(v["summary"]) for k, v in d["protocols"].items()}
    ours: dict[str, dict[str, dict[str, float]]] = {}
    for approach in p.reward_net.approaches:
        for agent in p.policy.agents:
            d = read_json(policy / f"{approach}_{agent}.json")
            for protocol, v in d["protocols"].items():
                for q in QUANTITIES.values():
                    ours.setdefault(protocol, {}).setdefault(q, {}).setdefault(approach, [])
                    ours[protocol][q][approach].append(float(v["summary"][f"{q}_mean"]))
    means = {
        protocol: {q: {a: sum(v) / len(v) for a, v in by_a.items()} for q, by_a in by_q.items()}
        for protocol, by_q in ours.items()
    }
    columns = {name: key for key, name in NET_COLUMN_NAMES.items()}
    printed: dict[str, dict[str, float]] = {}
    printed_rows: dict[str, dict[str, dict[str, str]]] = {}  # table -> Row -> column -> cell
    for table in QUANTITIES:
        path = paper_dir / f"{table}.csv"
        try:
            rows = printed_rows[table] = {r["Row"]: r for r in csv.DictReader(path.open())}
            printed[table] = {
                columns[c]: float(v) for c, v in rows["Mean"].items() if c in columns and v
            }
        except (OSError, KeyError, ValueError) as err:
            raise fail(f"{path}: cannot read the printed Mean row ({err})") from None
    distances = {  # protocol -> approach -> each agent's mean distance
        protocol: by_q["distance"] for protocol, by_q in ours.items()
    }
    try:
        rates = pass_rates(
            distances,
            _printed_agents(printed_rows["table_5_4"], columns),
            p.policy.min_distance,
            p.selection.confidence,
        )
    except ValueError as err:
        raise fail(f"{paper_dir / 'table_5_4.csv'}: {err}") from None
    confidence = p.selection.confidence
    text = render_controls(
        control_rows(printed, means, controls),
        controls,
        [selection_summary(rates, p.policy.min_distance, confidence)],
    )
    text += "\n" + render_selection(
        rates, p.policy.min_distance, confidence, len(p.policy.evaluation_seeds)
    )
    if protocols is not None:
        table = paper_dir / "table_5_3.csv"
        text += "\n" + _protocol_section(protocols, table, printed_rows["table_5_3"], columns)
    atomic_write_text(out, text)
    typer.echo(f"controls audit -> {out}")


def _printed_agents(rows: dict[str, dict[str, str]], columns: dict[str, str]) -> dict[str, int]:
    """The agents a printed table shows per approach: its ``g_<i>`` rows with a value in
    the approach's column (``rows``: Row -> column -> cell; ``columns``: column -> approach)."""
    return {
        approach: sum(1 for row, cells in rows.items() if row.startswith("g_") and cells[column])
        for column, approach in columns.items()
    }


def _protocol_section(
    protocols: Path, table: Path, rows: dict[str, dict[str, str]], columns: dict[str, str]
) -> str:
    """Study 2's settings beside table 5.3's Mean and Std rows (issue 20, item 5); ``rows``:
    ``table`` as audit-controls read it."""
    import csv

    from snake_trex.evaluation.controls import ProtocolSetting, Stat, render_protocols

    try:
        printed = {
            columns[c]: Stat(float(v), float(rows["Std"][c]))
            for c, v in rows["Mean"].items()
            if c in columns and v
        }
    except (KeyError, ValueError) as err:
        raise fail(f"{table}: cannot read the printed Mean and Std rows ({err})") from None
    try:
        with protocols.open(encoding="utf-8") as handle:
            settings = [
                ProtocolSetting(
                    r["variant"],
                    float(r["initial_std"]),
                    r["kind"],
                    r["protocol"],
                    int(r["n"]),
                    Stat(float(r["distance_mean"]), float(r["distance_std"])),
                    Stat(float(r["power_reward_mean"]), float(r["power_reward_std"])),
                )
                for r in csv.DictReader(handle)
                if r["variant"] in ("baseline", "std1")
            ]
    except (OSError, UnicodeDecodeError, KeyError, ValueError, TypeError) as err:
        raise fail(
            f"{protocols}: not study 2's protocols.csv ({type(err).__name__}: {err})"
        ) from None
    if not settings:
        raise fail(f"{protocols}: no rows of the baseline or std1 variants")
    return render_protocols(settings, printed, str(protocols))


def register(app: typer.Typer) -> None:
    app.command("probe")(probe)
    app.command("audit-controls")(audit_controls)
