"""Preference-learning stage commands: reward nets per (approach, seed), their evaluation."""

from __future__ import annotations

import time
from pathlib import Path

import typer

from snake_trex.commands._common import (
    DEMOS_OPTION,
    PARAMS_OPTION,
    check_approach,
    fail,
    load_params_or_exit,
    load_split_or_exit,
    setup_logging,
    write_metrics,
)


def _params_with_registered_names(path: Path):  # type: ignore[no-untyped-def]
    """Validated parameters whose approaches and loss are registered, or exit 2."""
    from snake_trex.preference.approaches import check_names

    p = load_params_or_exit(path)
    try:
        check_names(p.reward_net.approaches, p.reward_net.loss)
    except ValueError as err:
        raise fail(f"{path}: {err}") from None
    return p


def train_reward(
    params: Path = PARAMS_OPTION,
    approach: str = typer.Option(..., help="Approach: pair, triplet, naive_triplet, ..."),
    seed: int = typer.Option(
        ..., min=0, max=2**32 - 1, help="Seed of the sub-trajectories, tuples and the net."
    ),
    demonstrations: Path = DEMOS_OPTION,
    out: Path = typer.Option(..., help="PrefNet weights (state_dict) to write."),
    metrics: Path = typer.Option(..., help="JSON file for the dataset and training history."),
    progress: bool = typer.Option(True, help="Show a progress bar."),
) -> None:
    """Build the labelled tuples and train one PrefNet (sections 4.1-4.3, table A.3)."""
    setup_logging()
    p = _params_with_registered_names(params)
    import torch

    from snake_trex.preference.approaches import seeded_dataset
    from snake_trex.preference.prefnet import save_prefnet
    from snake_trex.preference.training import train_prefnet

    check_approach(p, approach)
    torch.set_num_threads(1)
    train, _ = load_split_or_exit(demonstrations, p.data.n_train, p.data.n_test, p.env.task)
    start = time.perf_counter()
    dataset = seeded_dataset(train, approach, p.data.n_sub, p.data.sub_len, seed)
    net, history = train_prefnet(dataset, p.reward_net.train_config(), seed=seed, progress=progress)
    save_prefnet(out, net)
    write_metrics(
        metrics,
        {
            "approach": approach,
            "seed": seed,
            "n_tuples": len(dataset),
            "tuple_size": dataset.tuple_size,
            "history": history.to_dict(),
        },
        params,
        "reward_net",
        start,
    )
    typer.echo(f"{approach} seed {seed}: {len(dataset)} tuples -> {out}")


def evaluate_ranking(
    params: Path = PARAMS_OPTION,
    demonstrations: Path = DEMOS_OPTION,
    reward_dir: Path = typer.Option(Path("models/reward"), help="Directory of reward nets."),
    out: Path = typer.Option(Path("repro/metrics/ranking.json"), help="Metrics JSON."),
) -> None:
    """NDCG (section 5.1) and Pearson / Spearman correlation (5.3) of every reward net."""
    start = time.perf_counter()
    setup_logging()
    p = _params_with_registered_names(params)
    import numpy as np
    import torch

    from snake_trex.evaluation.ranking import ranking_scores, reference_for_splits
    from snake_trex.preference.prefnet import PrefNetFileError, load_prefnet, predict_returns
    from snake_trex.preference.trajectories import cumulative_rewards, timesteps

    torch.set_num_threads(1)
    train, test = load_split_or_exit(demonstrations, p.data.n_train, p.data.n_test, p.env.task)
    ev = p.evaluation
    sizes = (("train", len(train)), ("test", len(test)))
    reference = reference_for_splits(sizes, ev.random_permutations, ev.random_seed)
    true_train, true_test = cumulative_rewards(train), cumulative_rewards(test)
    nets: dict[str, dict[str, dict]] = {}
    for approach in p.reward_net.approaches:
        for seed in p.reward_net.seeds:
            path = reward_dir / f"{approach}_{seed}.pt"
            try:
                net = load_prefnet(path)
            except PrefNetFileError as err:
                raise fail(str(err)) from None
            nets.setdefault(approach, {})[str(seed)] = ranking_scores(
                predict_returns(net, train), predict_returns(net, test), true_train, true_test
            )
    write_metrics(
        out,
        {
            "reference": reference,
            "timesteps": [int(t) for t in timesteps([*train, *test])],
            "ground_truth_returns": [float(x) for x in np.concatenate([true_train, true_test])],
            "nets": nets,
        },
        params,
        "ranking",
        start,
    )
    typer.echo(f"ranking metrics of {sum(len(v) for v in nets.values())} nets -> {out}")


def register(app: typer.Typer) -> None:
    app.command("train-reward")(train_reward)
    app.command("evaluate-ranking")(evaluate_ranking)
