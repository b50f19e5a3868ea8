"""Same bytes on another CPU? Reward nets and PPO under restricted kernel paths (issue 29).

What decides which kernels torch and numpy run is the CPU's instruction set: oneDNN
(``matmul_precision: medium``'s bfloat16 products) dispatches on AVX512-BF16 / AMX, MKL
(torch's BLAS, ``highest``'s float32 products) on AVX2 / AVX-512, ATen's own kernels
(element-wise, reductions, Adam) on its CPU capability, OpenBLAS (numpy's BLAS, the
numpy PPO update) on its core type. Each library can be held below what the CPU offers
by an environment variable read when it loads, so this script emulates other CPUs on
one machine: every configuration runs in a fresh subprocess with its variables set,
without the package's own pins (``SNAKE_TREX_NATIVE_KERNELS=1``) except on the path
``pinned``, which runs what every stage runs (``snake_trex._kernels.AVX2_KERNELS``).

Part 1, bytes: one PrefNet trained by the project's own ``train_prefnet`` at the
settings of ``--params`` (default: the calibration's HalfCheetah T-REX net, 10,020
pairs of 40 states, Bradley-Terry, its weight decay), on synthetic trajectories of the
task's observation size (``snake_trex.testing.synthetic``; only shapes and arithmetic
matter), ``--epochs`` epochs, for each matmul precision and each kernel path; the md5 of
the file ``save_prefnet`` writes. The same with ``MKL_CBWR=COMPATIBLE`` (MKL's
conditional numerical reproducibility: one code path on every x86 CPU) set on top.

Part 2, PPO: ``--ppo-steps`` timesteps of the demonstrator of ``--params``
(``make_ppo``, its own update and inference, and SB3's torch update and inference),
md5 of the policy's parameters, for each kernel path.

Part 3, cost: ``--rounds`` interleaved rounds of the precisions (and the MKL setting) on
the unrestricted path, CPU time (``time.process_time`` of the training) and wall time
per epoch, one torch thread.

Usage::

    python benchmarks/matmul_bytes.py [--params calibration/params/halfcheetah_trex.yaml]
        [--epochs 3] [--rounds 3] [--ppo-steps 8192] [--parts 1,2,3]

Prints the machine, one line per run and a table per part; exit 0.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from snake_trex.pipeline.provenance import KERNEL_ENV_VARS, cpu_model, kernel_record

ROOT = Path(__file__).resolve().parents[1]

#: Kernel paths: environment variables that hold a library below what the CPU offers.
#: ``native`` is this CPU unrestricted; the others emulate a CPU without the units.
PATHS: dict[str, dict[str, str]] = {
    "native": {},
    "pinned": {},  # the pipeline's own pins (snake_trex._kernels.AVX2_KERNELS)
    "onednn_avx512_core_vnni": {"ONEDNN_MAX_CPU_ISA": "AVX512_CORE_VNNI"},  # no bf16, no AMX
    "onednn_avx512_core": {"ONEDNN_MAX_CPU_ISA": "AVX512_CORE"},
    "onednn_avx2": {"ONEDNN_MAX_CPU_ISA": "AVX2"},
    "aten_avx2": {"ATEN_CPU_CAPABILITY": "avx2"},
    "aten_default": {"ATEN_CPU_CAPABILITY": "default"},
    "mkl_avx2": {"MKL_ENABLE_INSTRUCTIONS": "AVX2"},
    "openblas_skylakex": {"OPENBLAS_CORETYPE": "SkylakeX"},
    "openblas_haswell": {"OPENBLAS_CORETYPE": "Haswell"},
    "avx2_machine": {
        "ONEDNN_MAX_CPU_ISA": "AVX2",
        "ATEN_CPU_CAPABILITY": "avx2",
        "MKL_ENABLE_INSTRUCTIONS": "AVX2",
        "OPENBLAS_CORETYPE": "Haswell",
    },
}
#: Settings meant to give the same bytes on every path (set on top of a path's variables).
PINS: dict[str, dict[str, str]] = {
    "none": {},
    "mkl_compatible": {"MKL_CBWR": "COMPATIBLE"},
    "mkl_avx2_cnr": {"MKL_CBWR": "AVX2"},  # Intel's AVX2 CNR branch; AUTO's on other vendors
}
#: (precision, pin) of the reward-net runs.
NET_SETTINGS: tuple[tuple[str, str], ...] = (
    ("medium", "none"),
    ("highest", "none"),
    ("highest", "mkl_compatible"),
    ("highest", "mkl_avx2_cnr"),
)
#: Every variable a path or pin sets (cleared from the parent's environment first).
KERNEL_VARIABLES = sorted(
    {k for env in [*PATHS.values(), *PINS.values()] for k in env} | set(KERNEL_ENV_VARS)
)


def _md5(data: bytes) -> str:
    return hashlib.md5(data).hexdigest()


def _kernel_report() -> dict[str, object]:
    """What this process's libraries chose (torch is imported by then)."""
    record = kernel_record()
    blas = [f"{lib['internal_api']} {lib['architecture']}" for lib in record["numpy_blas"]]
    return {"aten": record["torch"]["cpu_capability"], "numpy_blas": blas}


def child_prefnet(params: Path, precision: str, epochs: int, seed: int) -> dict[str, object]:
    """Train one PrefNet as the ``reward_net`` stage does; its file's md5 and its cost."""
    import numpy as np
    import torch

    from snake_trex.config import load_params
    from snake_trex.envs.tasks import make_task_env
    from snake_trex.preference.noise_ranking import net_tuples
    from snake_trex.preference.prefnet import save_prefnet
    from snake_trex.preference.training import train_prefnet
    from snake_trex.preference.trajectories import Trajectory
    from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories

    torch.set_num_threads(1)  # as the stage (commands/reward.py)
    p = load_params(params)
    env = make_task_env(**p.env.kwargs())
    obs_dim = int(env.observation_space.shape[0])
    env.close()
    synthetic = make_trajectories(
        SyntheticConfig(n_trajectories=p.data.n_train, length=1000), np.random.default_rng(seed)
    )
    train = [
        Trajectory(
            states=t.states[:, :obs_dim],
            distance=t.distance,
            reward=t.reward,
            power_reward=None,
            timestep=t.timestep,
        )
        for t in synthetic
    ]
    approach = p.reward_net.approaches[0]
    dataset, _ = net_tuples(p, approach, seed, train=train)
    config = p.reward_net.train_config().model_copy(
        update={"epochs": epochs, "matmul_precision": precision}
    )
    cpu, wall = time.process_time(), time.perf_counter()
    net, history = train_prefnet(dataset, config, seed=seed)
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "net.pt"
        save_prefnet(path, net)
        file_md5 = _md5(path.read_bytes())
    return {
        **_kernel_report(),
        "net": f"{approach} of {Path(params).name}: {len(dataset)} tuples x "
        f"{dataset.tuple_size} x {dataset.sub_len} x {obs_dim}, loss {config.loss}",
        "md5": file_md5,
        "train_loss": history.train_loss,
        "val_accuracy": history.val_accuracy,
        "cpu_s_per_epoch": cpu / epochs,
        "wall_s_per_epoch": wall / epochs,
    }


def child_ppo(params: Path, update: str, steps: int) -> dict[str, object]:
    """``steps`` timesteps of the demonstrator's PPO; the md5 of the policy's parameters."""
    from stable_baselines3.common.vec_env import VecNormalize

    from snake_trex.config import load_params
    from snake_trex.rl.ppo import make_ppo, make_vec_env
    from snake_trex.rl.ppo_config import PPOConfig

    p = load_params(params)
    config = PPOConfig.from_section(
        p.demonstrator, update=update, inference=update, vec_env="dummy", total_timesteps=steps
    )
    venv = VecNormalize(
        make_vec_env(config.n_envs, p.env.kwargs(), None, "dummy"),
        norm_obs=True,
        norm_reward=False,
        clip_obs=config.clip_obs,
        gamma=config.gamma,
    )
    model = make_ppo(venv, config, p.demonstrator.seed)
    cpu = time.process_time()
    model.learn(total_timesteps=steps)
    cpu = time.process_time() - cpu
    state = model.policy.state_dict()
    digest = hashlib.md5()
    for name in sorted(state):
        digest.update(name.encode())
        digest.update(state[name].detach().cpu().contiguous().numpy().tobytes())
    venv.close()
    return {**_kernel_report(), "md5": digest.hexdigest(), "cpu_s": cpu}


def run_child(env: dict[str, str], args: list[str], pinned: bool = False) -> dict[str, object]:
    """This script's ``--child`` in a fresh process with ``env`` on top of a clean one;
    with the package's own kernel pins only if ``pinned`` (snake_trex._kernels)."""
    base = {k: v for k, v in os.environ.items() if k not in KERNEL_VARIABLES}
    native = {} if pinned else {"SNAKE_TREX_NATIVE_KERNELS": "1"}
    base.update({"OMP_NUM_THREADS": "1", "MUJOCO_GL": "egl", **native, **env})
    done = subprocess.run(
        [sys.executable, __file__, "--child", *args],
        env=base,
        capture_output=True,
        text=True,
        check=False,
    )
    if done.returncode != 0:
        raise SystemExit(f"child {args} with {env} failed:\n{done.stderr[-2000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def _environment(path: str, pin: str) -> dict[str, str]:
    return {**PATHS[path], **PINS[pin]}


def part_bytes(params: Path, epochs: int, seed: int) -> None:
    print(f"\n## Part 1: reward-net bytes, {epochs} epochs, seed {seed}")
    results: dict[tuple[str, str], dict[str, str]] = {}
    for precision, pin in NET_SETTINGS:
        for path in PATHS:
            r = run_child(
                _environment(path, pin),
                ["prefnet", str(params), precision, str(epochs), str(seed)],
                pinned=path == "pinned",
            )
            results.setdefault((precision, pin), {})[path] = str(r["md5"])
            print(
                f"{precision:8s} {pin:15s} {path:24s} md5 {r['md5']} aten {r['aten']} "
                f"train loss {r['train_loss'][0]:.6f} (epoch 1) val acc "
                f"{r['val_accuracy'][-1]:.4f} | {r['net']}",
                flush=True,
            )
    _table(results, "precision, pin")


def part_ppo(params: Path, steps: int) -> None:
    print(f"\n## Part 2: PPO ({params.name}'s demonstrator, {steps} timesteps)")
    results: dict[tuple[str, str], dict[str, str]] = {}
    for update in ("numpy", "torch"):
        for path in PATHS:
            r = run_child(
                PATHS[path], ["ppo", str(params), update, str(steps)], pinned=path == "pinned"
            )
            results.setdefault((f"update {update}", "none"), {})[path] = str(r["md5"])
            print(
                f"update {update:6s} {path:24s} md5 {r['md5']} aten {r['aten']} "
                f"numpy BLAS {r['numpy_blas']} ({r['cpu_s']:.1f} s CPU)",
                flush=True,
            )
    _table(results, "run")


def _table(results: dict[tuple[str, str], dict[str, str]], what: str) -> None:
    """Markdown table: per setting, each path's md5 prefix and whether it equals native's."""
    print(f"\n| {what} | " + " | ".join(PATHS) + " | paths with native's bytes |")
    print("| --- | " + " | ".join("---" for _ in PATHS) + " | --- |")
    for (first, pin), md5s in results.items():
        native = md5s["native"]
        same = sum(m == native for m in md5s.values())
        cells = " | ".join(m[:8] + ("" if m == native else " *") for m in md5s.values())
        label = first if pin == "none" else f"{first} + {pin}"
        print(f"| {label} | {cells} | {same} of {len(md5s)} |")
    print("(* : differs from the native path's bytes)")


def part_cost(params: Path, epochs: int, rounds: int, seed: int) -> None:
    print(f"\n## Part 3: cost, {rounds} interleaved rounds of {epochs} epochs, native path")
    cpu: dict[str, list[float]] = {}
    wall: dict[str, list[float]] = {}
    for round_ in range(rounds):
        order = NET_SETTINGS if round_ % 2 == 0 else tuple(reversed(NET_SETTINGS))
        for precision, pin in order:
            label = precision if pin == "none" else f"{precision} + {pin}"
            r = run_child(PINS[pin], ["prefnet", str(params), precision, str(epochs), str(seed)])
            cpu.setdefault(label, []).append(float(r["cpu_s_per_epoch"]))
            wall.setdefault(label, []).append(float(r["wall_s_per_epoch"]))
            print(
                f"round {round_ + 1} {label:26s} CPU {r['cpu_s_per_epoch']:.3f} s/epoch, "
                f"wall {r['wall_s_per_epoch']:.3f} s/epoch (load {os.getloadavg()[0]:.2f})",
                flush=True,
            )
    base = statistics.median(cpu["medium"])
    print("\n| setting | CPU s/epoch, median (rounds) | x medium | wall s/epoch, median |")
    print("| --- | --- | --- | --- |")
    for label in cpu:
        med = statistics.median(cpu[label])
        rounds_text = ", ".join(f"{x:.2f}" for x in cpu[label])
        print(
            f"| {label} | {med:.2f} ({rounds_text}) | {med / base:.2f} | "
            f"{statistics.median(wall[label]):.2f} |"
        )


def main() -> None:
    if len(sys.argv) > 1 and sys.argv[1] == "--child":
        kind, rest = sys.argv[2], sys.argv[3:]
        if kind == "prefnet":
            out = child_prefnet(Path(rest[0]), rest[1], int(rest[2]), int(rest[3]))
        else:
            out = child_ppo(Path(rest[0]), rest[1], int(rest[2]))
        print(json.dumps(out))
        return
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--params", type=Path, default=ROOT / "calibration/params/halfcheetah_trex.yaml"
    )
    parser.add_argument("--epochs", type=int, default=3)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--ppo-steps", type=int, default=8192)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--parts", default="1,2,3", help="comma-separated parts to run")
    args = parser.parse_args()
    parts = {int(x) for x in args.parts.split(",")}
    import torch

    print(
        f"machine: {cpu_model()}, {os.cpu_count()} CPUs, load "
        f"{os.getloadavg()[0]:.2f}; torch {torch.__version__}; python {platform.python_version()}"
    )
    print(f"command: {' '.join(sys.argv)}")
    started = time.perf_counter()
    if 1 in parts:
        part_bytes(args.params, args.epochs, args.seed)
    if 2 in parts:
        part_ppo(args.params, args.ppo_steps)
    if 3 in parts:
        part_cost(args.params, args.epochs, args.rounds, args.seed)
    print(f"\n{time.perf_counter() - started:.0f} s in all (load {os.getloadavg()[0]:.2f})")


if __name__ == "__main__":
    main()
