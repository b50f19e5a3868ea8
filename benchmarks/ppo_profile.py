"""Where a PPO iteration's time goes, and what each speed-up of issue 12 gains.

Set-ups (``--child KIND SETUP``), each the demonstrator's (``params.demonstrator``,
curriculum) or one ``policy`` stage's (``params.policy``, a PrefNet as learned reward,
reward normalisation):

* ``sb3``: SB3's ``PPO``, ``DummyVecEnv``, torch roll-out forward passes (the first re-run);
* ``update``: ``update: numpy`` only (LeanPPO's numpy update; the second re-run's settings);
* ``pipeline``: ``params.yaml`` as it is (numpy update, ``inference: numpy`` for the policy
  and the learned reward, ``vec_env: threads``);
* ``pipeline-1thread``: the same with ``vec_env: dummy`` (one thread; same results).

Part 1, profile of ``sb3`` and ``pipeline-1thread`` (one thread, so that the parts add up),
each timed over whole PPO iterations of 2048 steps after one warm-up iteration, split into

* physics: ``mujoco.mj_step`` (the 5 substeps of every control step),
* envs: the rest of the 8 snakes' ``step`` (Python), their ``Monitor`` and the VecEnv,
* reward net: the batched PrefNet forward pass of :class:`LearnedRewardVecEnv`,
* reward wrapper: the rest of :class:`LearnedRewardVecEnv` (states, infos),
* vecnormalize: SB3's observation (and reward) normalisation,
* policy: the policy forward in the roll-out (inference, sampling, log-probabilities),
* buffer: ``RolloutBuffer.add``,
* logging: the learning-curve callback,
* other roll-out: the rest of SB3's ``collect_rollouts`` loop (tensors, clipping, GAE),
* update: PPO's 10 epochs of 32 minibatches (table A.1/A.2, fixed).

Part 2, every set-up in a fresh process from the same seed, in alternating order,
``--rounds`` times; the SHA-256 of the trained parameters and observation statistics
says whether a set-up changes results (``same as``: the set-ups with equal digests).

Part 3, two at a time: a ``policy`` stage in ``pipeline`` and in ``pipeline-1thread``
alone, then two copies at once (as ``repro run-pipeline --jobs 2`` runs two stages),
``--rounds`` times: what the worker thread gains for a stage that runs alone, and whether
the worker threads of two stages slow each other down.

Usage: ``python benchmarks/ppo_profile.py [--iterations 4] [--rounds 3] [--parts 1,2,3]``
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import os
import statistics
import subprocess
import sys
import time

ITERATION = 2048


CANDIDATES = ("sb3", "update", "pipeline", "pipeline-1thread")


def _build(kind: str, candidate: str):  # type: ignore[no-untyped-def]
    """The demonstrator's or a policy stage's PPO in set-up ``candidate`` (module doc)."""
    import torch
    from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

    from snake_trex.config import load_params
    from snake_trex.envs.curriculum import TargetVelocityCurriculum
    from snake_trex.preference.prefnet import PrefNet
    from snake_trex.rl import ppo
    from snake_trex.rl.learned_reward import LearnedReward
    from snake_trex.rl.policy import make_learned_reward_env
    from snake_trex.rl.ppo_config import PPOConfig
    from snake_trex.testing.ppo import sb3_ppo

    p = load_params("params.yaml")
    section = p.demonstrator if kind == "demonstrator" else p.policy
    config = PPOConfig.from_section(section)
    if candidate in ("sb3", "update"):
        config = config.model_copy(
            update={"update": "numpy", "inference": "torch", "vec_env": "dummy"}
        )
    elif candidate == "pipeline-1thread":
        config = config.model_copy(update={"vec_env": "dummy"})
    lean = ppo.LeanDummyVecEnv
    if candidate == "sb3":  # SB3's own DummyVecEnv, with its deep copy of the infos
        ppo.LeanDummyVecEnv = lambda fns, threads=1: DummyVecEnv(fns)  # type: ignore[misc]
    try:
        if kind == "demonstrator":
            curriculum = TargetVelocityCurriculum()
            venv = ppo.make_vec_env(config.n_envs, None, curriculum, config.vec_env)
            env = VecNormalize(venv, norm_obs=True, norm_reward=False, clip_obs=config.clip_obs)
        else:
            torch.manual_seed(0)
            reward = LearnedReward((PrefNet(),), inference=config.inference)
            env = make_learned_reward_env(reward, config, target_velocity=p.rollout.target_velocity)
    finally:
        ppo.LeanDummyVecEnv = lean  # type: ignore[misc]
    with sb3_ppo() if candidate == "sb3" else contextlib.nullcontext():
        return ppo.make_ppo(env, config, seed=0), env


def _timed(obj, name: str, bucket: list[float]) -> None:  # type: ignore[no-untyped-def]
    inner = getattr(obj, name)

    def wrapper(*args, **kwargs):  # type: ignore[no-untyped-def]
        start = time.perf_counter()
        try:
            return inner(*args, **kwargs)
        finally:
            bucket[0] += time.perf_counter() - start

    setattr(obj, name, wrapper)


def profile(kind: str, candidate: str, iterations: int) -> dict[str, float]:
    """Seconds per PPO iteration, by part (exclusive times: nested parts are subtracted)."""
    import mujoco

    from snake_trex.rl.curves import LearningCurveCallback
    from snake_trex.rl.reward_wrapper import LearnedRewardVecEnv

    model, env = _build(kind, candidate)
    model.learn(ITERATION)  # warm-up
    names = ("physics", "envs", "reward net", "reward wrapper", "vecnormalize", "policy", "buffer")
    t = {k: [0.0] for k in (*names, "logging", "roll-out", "update")}
    real_step = mujoco.mj_step
    _timed(mujoco, "mj_step", t["physics"])  # the env calls it as mujoco.mj_step
    learned = env.venv if isinstance(env.venv, LearnedRewardVecEnv) else None
    dummy = learned.venv if learned is not None else env.venv
    _timed(dummy, "step_wait", t["envs"])
    if learned is not None:
        _timed(learned, "learned_reward", t["reward net"])
        _timed(learned, "step_wait", t["reward wrapper"])
    _timed(env, "step_wait", t["vecnormalize"])
    if getattr(model, "inference", "torch") == "numpy":
        from snake_trex.rl import ppo_update

        _timed(ppo_update, "_numpy_forward", t["policy"])  # looked up per roll-out
    else:
        _timed(model.policy, "forward", t["policy"])
    _timed(model.rollout_buffer, "add", t["buffer"])
    _timed(model, "collect_rollouts", t["roll-out"])
    _timed(model, "train", t["update"])
    curve = LearningCurveCallback(None, 10**7, "profile")
    _timed(curve, "_on_step", t["logging"])
    start = time.perf_counter()
    model.learn(iterations * ITERATION, reset_num_timesteps=False, callback=curve)
    wall = time.perf_counter() - start
    mujoco.mj_step = real_step
    s = {k: v[0] / iterations for k, v in t.items()}
    inner = s["reward wrapper"] if learned is not None else s["envs"]
    out = {
        "physics": s["physics"],
        "envs": s["envs"] - s["physics"],  # the 8 snakes' Python step, Monitor, DummyVecEnv
        "reward net": s["reward net"],
        "reward wrapper": (s["reward wrapper"] - s["envs"] - s["reward net"]) if learned else 0.0,
        "vecnormalize": s["vecnormalize"] - inner,
        "policy": s["policy"],  # SB3's policy forward: inference and sampling
        "buffer": s["buffer"],
        "logging": s["logging"],
        "other roll-out": s["roll-out"]
        - s["vecnormalize"]
        - s["policy"]
        - s["buffer"]
        - s["logging"],
        "update": s["update"],
    }
    out["total"] = wall / iterations
    return out


def one_run(kind: str, candidate: str, iterations: int) -> None:
    """Child process: train ``iterations`` iterations, print steps/s and the digest."""
    model, env = _build(kind, candidate)
    start = time.perf_counter()
    model.learn(iterations * ITERATION)
    rate = iterations * ITERATION / (time.perf_counter() - start)
    digest = hashlib.sha256()
    for tensor in model.policy.state_dict().values():
        digest.update(tensor.numpy().tobytes())
    digest.update(env.obs_rms.mean.tobytes() + env.obs_rms.var.tobytes())
    env.close()
    print(json.dumps({"rate": rate, "digest": digest.hexdigest()}))


def _start_child(iterations: int, kind: str, candidate: str) -> subprocess.Popen:
    """This script as ``--child KIND CANDIDATE`` in a fresh process (stdout piped)."""
    cmd = [sys.executable, __file__, "--iterations", str(iterations), "--child", kind, candidate]
    return subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True)


def _child_result(proc: subprocess.Popen) -> dict:
    """The child's last stdout line: ``{"rate": timesteps/s, "digest": sha256}``."""
    out, _ = proc.communicate()
    if proc.returncode:
        raise SystemExit(f"child {proc.args} failed with exit {proc.returncode}")
    return json.loads(out.strip().splitlines()[-1])


def part_profile(iterations: int) -> None:
    """Part 1: where an iteration's time goes (one thread, so the parts add up)."""
    for kind in ("demonstrator", "policy"):
        for candidate in ("sb3", "pipeline-1thread"):
            parts = profile(kind, candidate, iterations)
            total = parts.pop("total")
            print(f"\n{kind}, {candidate}: {total:.3f} s per iteration of {ITERATION} steps")
            for name, seconds in parts.items():
                print(f"  {name:14s} {seconds:.3f} s  {seconds / total:6.1%}")


def part_setups(iterations: int, rounds: int) -> None:
    """Part 2: every set-up in a fresh process, alternating order; digests compared."""
    for kind in ("demonstrator", "policy"):
        rates: dict[str, list[float]] = {c: [] for c in CANDIDATES}
        digests: dict[str, set[str]] = {c: set() for c in CANDIDATES}
        for r in range(rounds):
            order = CANDIDATES if r % 2 == 0 else CANDIDATES[::-1]
            for candidate in order:
                result = _child_result(_start_child(iterations, kind, candidate))
                rates[candidate].append(result["rate"])
                digests[candidate].add(result["digest"])
        base = statistics.median(rates["sb3"])
        print(f"\n{kind}: set-ups ({rounds} rounds, median)")
        print("| set-up | timesteps/s (rounds) | vs sb3 | same results as |")
        print("| --- | --- | --- | --- |")
        for candidate in CANDIDATES:
            med = statistics.median(rates[candidate])
            same = [
                c
                for c in CANDIDATES
                if c != candidate and len(digests[c]) == 1 and digests[c] == digests[candidate]
            ]
            print(
                f"| {candidate} | {med:.0f} ("
                + ", ".join(f"{x:.0f}" for x in rates[candidate])
                + f") | {med / base:.3f}x | {', '.join(same) or '-'} |"
            )


def part_pairs(iterations: int, rounds: int) -> None:
    """Part 3: a policy stage alone and two at once, with and without the worker thread."""
    setups = ("pipeline", "pipeline-1thread")
    alone: dict[str, list[float]] = {c: [] for c in setups}
    paired: dict[str, list[float]] = {c: [] for c in setups}
    for r in range(rounds):
        for setup in setups if r % 2 == 0 else setups[::-1]:
            alone[setup].append(_child_result(_start_child(iterations, "policy", setup))["rate"])
            procs = [_start_child(iterations, "policy", setup) for _ in range(2)]
            paired[setup].extend(_child_result(p)["rate"] for p in procs)
    print(f"\npolicy stage alone and two at once ({rounds} rounds, median timesteps/s)")
    print("| set-up | alone (rounds) | two at once, each (runs) | two at once vs alone |")
    print("| --- | --- | --- | --- |")
    for setup in setups:
        a, b = statistics.median(alone[setup]), statistics.median(paired[setup])
        print(
            f"| {setup} | {a:.0f} ("
            + ", ".join(f"{x:.0f}" for x in alone[setup])
            + f") | {b:.0f} ("
            + ", ".join(f"{x:.0f}" for x in paired[setup])
            + f") | {b / a:.3f}x per process, {2 * b / a:.2f}x throughput |"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=4)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--parts", default="1,2,3", help="which parts to run, e.g. 3 or 1,2")
    parser.add_argument("--child", nargs=2, metavar=("KIND", "CANDIDATE"), help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.child:
        one_run(*args.child, args.iterations)
        return
    parts = {p.strip() for p in args.parts.split(",")}
    if not parts <= {"1", "2", "3"}:
        parser.error(f"--parts: expected some of 1,2,3, got {args.parts!r}")
    from snake_trex.pipeline.provenance import cpu_model

    print(f"machine: {cpu_model()}, {os.cpu_count()} cores; load average {os.getloadavg()}")
    if "1" in parts:
        part_profile(args.iterations)
    if "2" in parts:
        part_setups(args.iterations, args.rounds)
    if "3" in parts:
        part_pairs(args.iterations, args.rounds)


if __name__ == "__main__":
    main()
