"""Preference-learning stage commands: reward nets per (approach, seed), their evaluation."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from snake_trex.commands._common import DEMOS_OPTION, PARAMS_OPTION, fail, setup_logging

LISTWISE_OPTION = typer.Option(
    False,
    "--listwise",
    help="The listwise extension's nets (beyond the thesis, issue 27): extension_listwise's "
    "loss and approaches in place of reward_net's, every other setting as reward_net's.",
)


def _params_with_registered_names(path: Path, listwise: bool = False):  # type: ignore[no-untyped-def]
    """Validated parameters whose approaches and losses are registered and fit (those of
    ``reward_net`` and ``extension_listwise``), or exit 2 naming the key; with
    ``listwise`` the extension's loss and approaches in ``reward_net``."""
    from snake_trex.commands._params import listwise_or_exit, load_params_or_exit
    from snake_trex.preference.approaches import check_param_names

    p = load_params_or_exit(path)
    try:
        check_param_names(p)
    except ValueError as err:
        raise fail(f"{path}: {err}") from None
    return listwise_or_exit(p, path, listwise)


def _noise_demonstrations(p, path: Path | None, approach: str):  # type: ignore[no-untyped-def]
    """The noise roll-outs of ``path`` when ``reward_net.demonstrations`` uses them, or exit
    2 naming the option or the file and the problem. With ``checkpoints`` the file is not
    read (a study's pipeline passes it to every variant: studies/remedies/)."""
    mode = p.reward_net.demonstrations
    if mode == "checkpoints":
        return []
    if path is None:
        raise fail(f"--noise-demonstrations: required when reward_net.demonstrations is {mode!r}")
    from snake_trex.preference.approaches import get_approach
    from snake_trex.preference.noise_ranking import check_noise_trajectories
    from snake_trex.preference.trajectories import TrajectoryFileError, load_trajectories

    try:
        trajectories = load_trajectories(path, p.env.task, p.reward_net.inputs)
        check_noise_trajectories(
            trajectories, get_approach(approach).tuple_size, p.reward_net.noise_margin
        )
    except (TrajectoryFileError, ValueError) as err:
        raise fail(str(err) if str(path) in str(err) else f"{path}: {err}") from None
    length, sub_len = trajectories[0].length, p.data.sub_len
    if length < sub_len + 1:
        raise fail(f"{path}: roll-outs of {length} steps, too short for data.sub_len {sub_len}")
    return trajectories


def train_reward(
    params: Path = PARAMS_OPTION,
    approach: str = typer.Option(..., help="Approach: pair, triplet, naive_triplet, ..."),
    seed: int = typer.Option(
        ..., min=0, max=2**32 - 1, help="Seed of the sub-trajectories, tuples and the net."
    ),
    demonstrations: Path = typer.Option(
        Path("data/demonstrations.npz"),
        help="Trajectory file of the checkpoints (unused if reward_net.demonstrations is noise).",
    ),
    noise_demonstrations: Path | None = typer.Option(
        None,
        help="Noise roll-outs of repro rollout-noise; required if reward_net.demonstrations "
        "is noise or mixed (D-REX).",
    ),
    out: Path = typer.Option(..., help="PrefNet weights (state_dict) to write."),
    metrics: Path = typer.Option(..., help="JSON file for the dataset and training history."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
    listwise: bool = LISTWISE_OPTION,
) -> None:
    """Build the labelled tuples and train one PrefNet (sections 4.1-4.3, table A.3).

    The tuples are the thesis' from the checkpoints' demonstrations, or (beyond the
    thesis) D-REX's from noise roll-outs, or both: reward_net.demonstrations. With
    --listwise the net is the extension's: the same tuples as the thesis' net of this
    approach and seed, trained with extension_listwise.loss.
    """
    from snake_trex.commands._demonstrations import load_split_or_exit
    from snake_trex.commands._metrics import write_metrics
    from snake_trex.commands._params import check_approach

    setup_logging()
    p = _params_with_registered_names(params, listwise)
    import torch

    from snake_trex.preference.noise_ranking import net_tuples
    from snake_trex.preference.prefnet import save_prefnet
    from snake_trex.preference.training import train_prefnet

    check_approach(p, approach, "extension_listwise" if listwise else "reward_net")
    mode = p.reward_net.demonstrations
    noise = _noise_demonstrations(p, noise_demonstrations, approach)
    torch.set_num_threads(1)
    train = []
    if mode != "noise":
        train, _ = load_split_or_exit(
            demonstrations, p.data.n_train, p.data.n_test, p.env.task, p.reward_net.inputs
        )
    if train and noise and train[0].obs_dim != noise[0].obs_dim:
        raise fail(
            f"{noise_demonstrations}: observations of size {noise[0].obs_dim}, but "
            f"{demonstrations}'s are {train[0].obs_dim}"
        )
    start = time.perf_counter()
    dataset, counts = net_tuples(p, approach, seed, train=train, noise=noise)
    net, history = train_prefnet(dataset, p.reward_net.train_config(), seed=seed, progress=progress)
    save_prefnet(out, net)
    write_metrics(
        metrics,
        {
            "approach": approach,
            "seed": seed,
            "loss": p.reward_net.loss,
            "demonstrations": mode,
            "inputs": p.reward_net.inputs,
            "n_tuples": len(dataset),
            "n_tuples_per_family": counts,
            "tuple_size": dataset.tuple_size,
            "history": history.to_dict(),
        },
        params,
        "reward_net_listwise" if listwise else "reward_net",
        start,
    )
    typer.echo(f"{approach} seed {seed}: {len(dataset)} tuples ({mode}) -> {out}")


def evaluate_ranking(
    params: Path = PARAMS_OPTION,
    demonstrations: Path = DEMOS_OPTION,
    reward_dir: Path = typer.Option(Path("models/reward"), help="Directory of reward nets."),
    out: Path = typer.Option(Path("repro/metrics/ranking.json"), help="Metrics JSON."),
    listwise: bool = LISTWISE_OPTION,
) -> None:
    """NDCG (section 5.1), Pearson / Spearman correlation (5.3) and Kendall's τ of every
    reward net (with --listwise: of the extension's nets, extension_listwise.approaches x
    reward_net.seeds)."""
    from snake_trex.commands._demonstrations import load_split_or_exit
    from snake_trex.commands._metrics import write_metrics

    start = time.perf_counter()
    setup_logging()
    p = _params_with_registered_names(params, listwise)
    import numpy as np
    import torch

    from snake_trex.evaluation.ranking import ranking_scores, reference_for_splits
    from snake_trex.preference.prefnet import PrefNetFileError, load_prefnet, predict_returns
    from snake_trex.preference.trajectories import cumulative_rewards, timesteps

    torch.set_num_threads(1)
    inputs = p.reward_net.inputs
    train, test = load_split_or_exit(
        demonstrations, p.data.n_train, p.data.n_test, p.env.task, inputs
    )
    ev = p.evaluation
    sizes = (("train", len(train)), ("test", len(test)))
    reference = reference_for_splits(sizes, ev.random_permutations, ev.random_seed)
    true_train, true_test = cumulative_rewards(train), cumulative_rewards(test)
    nets: dict[str, dict[str, dict]] = {}
    for approach in p.reward_net.approaches:
        for seed in p.reward_net.seeds:
            path = reward_dir / f"{approach}_{seed}.pt"
            try:
                net = load_prefnet(
                    path, train[0].obs_dim, inputs=inputs, action_dim=train[0].action_dim
                )
            except PrefNetFileError as err:
                raise fail(str(err)) from None
            nets.setdefault(approach, {})[str(seed)] = ranking_scores(
                predict_returns(net, train), predict_returns(net, test), true_train, true_test
            )
    write_metrics(
        out,
        {
            "loss": p.reward_net.loss,
            "reference": reference,
            "timesteps": [int(t) for t in timesteps([*train, *test])],
            "ground_truth_returns": [float(x) for x in np.concatenate([true_train, true_test])],
            "nets": nets,
        },
        params,
        "ranking_listwise" if listwise else "ranking",
        start,
    )
    typer.echo(f"ranking metrics of {sum(len(v) for v in nets.values())} nets -> {out}")


def register(app: typer.Typer) -> None:
    app.command("train-reward")(train_reward)
    app.command("evaluate-ranking")(evaluate_ranking)
