"""Benchmark: train one PrefNet at paper scale on one CPU thread.

Paper scale (sections 4.1-4.3, table A.3): 200 training trajectories of 1000 steps,
100 sub-trajectories of 50 states each (20,000), 10,000 pairs, 15 epochs, Adam at
5e-5, 90/10 split.  The trajectories are synthetic (``snake_trex.testing.synthetic``);
only the shapes matter for the timing.

Usage::

    .venv/bin/python benchmarks/prefnet_speed.py [--approach pair] [--epochs 15]
        [--batch-size 64] [--threads 1] [--loss thesis_bce] [--matmul-precision medium|highest]

Prints the dataset-building and training wall-clock seconds; the goal is < 60 s of
training.
"""

from __future__ import annotations

import argparse
import logging
import platform
import time

import snake_trex  # noqa: F401  (first: the stages' kernel pins, snake_trex._kernels)

# isort: split
import numpy as np
import torch

from snake_trex.preference.approaches import build_dataset
from snake_trex.preference.training import train_prefnet
from snake_trex.testing.params import train_config
from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--approach", default="pair")
    parser.add_argument("--loss", default="thesis_bce")
    parser.add_argument("--epochs", type=int, default=15)
    parser.add_argument("--batch-size", type=int, default=train_config().batch_size)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--matmul-precision", default=train_config().matmul_precision, choices=["highest", "medium"]
    )
    parser.add_argument("--verbose", action="store_true", help="log every epoch")
    args = parser.parse_args()

    torch.set_num_threads(args.threads)
    if args.verbose:
        logging.basicConfig(level=logging.INFO, format="%(message)s")

    started = time.perf_counter()
    trajectories = make_trajectories(
        SyntheticConfig(n_trajectories=200, length=1000), np.random.default_rng(args.seed)
    )
    dataset = build_dataset(
        trajectories, args.approach, n_sub=100, sub_len=50, rng=np.random.default_rng(args.seed + 1)
    )
    built = time.perf_counter()
    config = train_config(
        epochs=args.epochs,
        batch_size=args.batch_size,
        loss=args.loss,
        matmul_precision=args.matmul_precision,
    )
    cpu_started = time.process_time()
    _, history = train_prefnet(dataset, config, seed=args.seed)
    trained = time.perf_counter()
    cpu_seconds = time.process_time() - cpu_started

    print(
        f"machine: {platform.processor() or platform.machine()}, torch {torch.__version__}, "
        f"threads {torch.get_num_threads()}, CPU capability "
        f"{torch.backends.cpu.get_cpu_capability()}, matmul precision {args.matmul_precision}"
    )
    print(
        f"dataset: {len(dataset)} {args.approach} tuples x {dataset.tuple_size} x "
        f"{dataset.sub_len} states ({history.n_train} train / {history.n_val} val)"
    )
    print(f"build_dataset: {built - started:.1f} s (incl. synthetic trajectories)")
    print(
        f"train_prefnet: {trained - built:.1f} s for {args.epochs} epochs, batch "
        f"{args.batch_size} ({np.mean(history.epoch_seconds):.2f} s/epoch); "
        f"process CPU time {cpu_seconds:.1f} s"
    )
    print(f"final val loss {history.val_loss[-1]:.4f}, val accuracy {history.val_accuracy[-1]:.4f}")


if __name__ == "__main__":
    main()
