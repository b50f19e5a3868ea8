"""The `repro` stage commands: parameter validation and bad input give exit 2, no traceback."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from typer.testing import CliRunner

from conftest import ROOT, cli_one_line_exit_2
from snake_trex.cli import app
from snake_trex.config import ConfigError, load_params, merge_overrides, read_yaml

runner = CliRunner()


def _params_with(tmp_path: Path, overrides: dict) -> Path:
    data = merge_overrides(read_yaml(ROOT / "params.yaml"), overrides)
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_paper_params_and_smoke_profile_are_valid(tmp_path: Path) -> None:
    assert load_params(ROOT / "params.yaml").demonstrator.total_timesteps == 1_500_000
    out = tmp_path / "smoke.yaml"
    result = runner.invoke(
        app,
        [
            "params",
            "--base",
            str(ROOT / "params.yaml"),
            "--overlay",
            str(ROOT / "params" / "smoke.yaml"),
            "--out",
            str(out),
        ],
    )
    assert result.exit_code == 0, result.output
    smoke = load_params(out)
    assert smoke.demonstrator.total_timesteps < 100_000
    assert smoke.reward_net.approaches == ("pair", "triplet", "naive_triplet")


def test_bad_parameters_name_the_key(tmp_path: Path) -> None:
    cases = {
        "demonstrator.total_timesteps": {"demonstrator": {"total_timesteps": -1}},
        "reward_net.split_ratio": {"reward_net": {"split_ratio": 1.5}},
        "reward_net.approaches": {"reward_net": {"approaches": ["pair", "quadruplet"]}},
        "policy.nonsense": {"policy": {"nonsense": 3}},
        "rollout.deterministic": {"rollout": {"deterministic": "sometimes"}},
        # the learned-reward choices and the evaluation (docs/rl.md)
        "policy.reward_ensemble": {"policy": {"reward_ensemble": "median"}},
        "policy.ensemble_std_weight": {"policy": {"ensemble_std_weight": -1.0}},
        "policy.reward_bound": {"policy": {"reward_bound": "sometimes"}},
        "policy.ctrl_cost": {"policy": {"ctrl_cost": float("inf")}},
        "policy.evaluation_seeds": {"policy": {"evaluation_seeds": [0, 1, 2]}},
        "policy.table_protocol": {"policy": {"table_protocol": "best_of_five"}},
        "policy.agents": {"policy": {"agents": [0, -1]}},
        "reward_net.seeds": {"reward_net": {"seeds": [0, 0, 2]}},
        "reward_net.input_normalization": {"reward_net": {"input_normalization": "minmax"}},
        "reward_net.weight_decay": {"reward_net": {"weight_decay": -0.1}},
        "reward_net.masked_inputs": {"reward_net": {"masked_inputs": ["servo_force"]}},
        "reward_net.inputs": {"reward_net": {"inputs": "action"}},  # issue 28
        "controls.kinds": {"controls": {"kinds": ["untrained", "untrained"]}},
        # issue 29: an initial std exp(log_std_init) that float32 cannot hold
        "policy.log_std_init": {"policy": {"log_std_init": -200.0}},
        "demonstrator.log_std_init": {"demonstrator": {"log_std_init": 89.0}},
        "selection.confidence": {"selection": {"confidence": 1.0}},
    }
    for key, overrides in cases.items():
        path = _params_with(tmp_path, overrides)
        result = runner.invoke(app, ["params", "--base", str(path)])
        cli_one_line_exit_2(result, key)
        # every stage validates before doing any work (names of approaches and losses: the
        # stages that use the registries)
        stage = ["rollout", "--checkpoints", "x"]
        if key == "reward_net.approaches":
            stage = [
                "train-reward",
                "--approach",
                "pair",
                "--seed",
                "0",
                "--out",
                "x",
                "--metrics",
                "y",
            ]
        result = runner.invoke(app, [stage[0], "--params", str(path), *stage[1:]])
        cli_one_line_exit_2(result, key)


def test_an_initial_std_ppo_cannot_start_from_is_refused_by_name(tmp_path: Path) -> None:
    # issue 29: PPO's Gaussian computes log-probabilities with the variance
    # exp(2 log_std_init) in float32, whose smallest normal value is 1.18e-38 (log -87.34)
    # and largest 3.4e38 (log 88.72): |log_std_init| < 43.67 and < 44.36
    for value, problem in ((-43.7, "underflows float32"), (-1e39, "underflows float32"),
                           (44.4, "overflows float32"), (1e300, "overflows float32"),
                           (float("inf"), "finite number"), (float("nan"), "finite number"),
                           ("-1.0", "valid number")):  # fmt: skip
        for section in ("demonstrator", "policy"):
            path = _params_with(tmp_path, {section: {"log_std_init": value}})
            result = runner.invoke(app, ["params", "--base", str(path)])
            cli_one_line_exit_2(result, f"{section}.log_std_init", problem)
    for value in (-43.6, 0.0, 44.3):  # variances 1.2e-38, 1 and 3.3e38 are normal float32s
        path = _params_with(tmp_path, {"policy": {"log_std_init": value}})
        result = runner.invoke(app, ["params", "--base", str(path)])
        assert result.exit_code == 0, (value, result.output)


def test_a_loss_that_does_not_fit_the_approaches_is_refused_by_name(
    tmp_path: Path, indifferent_approach
) -> None:  # type: ignore[no-untyped-def]

    def refused(overrides: dict, expected: str) -> None:
        path = _params_with(tmp_path, overrides)
        stages = [
            ["params", "--base", str(path)],
            [
                *("train-reward", "--params", str(path), "--approach", "pair", "--seed", "0"),
                *("--out", str(tmp_path / "n.pt"), "--metrics", str(tmp_path / "m.json")),
            ],
            ["evaluate-ranking", "--params", str(path), "--out", str(tmp_path / "r.json")],
        ]
        for args in stages:
            cli_one_line_exit_2(runner.invoke(app, args), expected)
        assert not any(tmp_path.glob("[nmr].*"))  # nothing written

    # Bradley-Terry on the thesis' triplets
    refused({"reward_net": {"loss": "bradley_terry"}}, "reward_net.loss: 'bradley_terry' takes")
    # Plackett-Luce fits every registered approach (pairs: Bradley-Terry)...
    listwise = {"reward_net": {"loss": "plackett_luce", "approaches": ["pair", "trex_triplet"]}}
    result = runner.invoke(app, ["params", "--base", str(_params_with(tmp_path, listwise))])
    assert result.exit_code == 0, result.output
    # ... but not labels that give no order
    refused(
        {"reward_net": {"loss": "plackett_luce",
                        "approaches": ["pair", indifferent_approach.name]}},
        "reward_net.loss: 'plackett_luce' needs labels that order",
    )  # fmt: skip
    # an approach no registry knows
    refused({"reward_net": {"approaches": ["pair", "quadruplet"]}}, "reward_net.approaches")


def test_missing_and_malformed_inputs(tmp_path: Path) -> None:
    params = str(ROOT / "params.yaml")
    missing = tmp_path / "none.npz"
    result = runner.invoke(
        app,
        [
            "train-reward",
            "--params",
            params,
            "--approach",
            "pair",
            "--seed",
            "0",
            "--demonstrations",
            str(missing),
            "--out",
            str(tmp_path / "n.pt"),
            "--metrics",
            str(tmp_path / "m.json"),
        ],
    )
    cli_one_line_exit_2(result, "none.npz")
    truncated = tmp_path / "demos.npz"
    truncated.write_bytes(b"PK\x03\x04 not really a zip")
    result = runner.invoke(
        app, ["evaluate-ranking", "--params", params, "--demonstrations", str(truncated)]
    )
    cli_one_line_exit_2(result, "demos.npz")
    result = runner.invoke(
        app,
        [
            "train-reward",
            "--params",
            params,
            "--approach",
            "quad",
            "--seed",
            "0",
            "--out",
            "x",
            "--metrics",
            "y",
        ],
    )
    cli_one_line_exit_2(result, "--approach")
    result = runner.invoke(
        app, ["make-tables", "--params", params, "--ranking", str(tmp_path / "no.json")]
    )
    cli_one_line_exit_2(result, "no.json")


def test_masked_inputs_are_the_snakes_only(tmp_path: Path) -> None:
    # issue 20 (g): the input groups are the snake's; a standard task's net sees every input
    hopper = read_yaml(ROOT / "calibration" / "params" / "hopper_trex.yaml")
    path = tmp_path / "hopper.yaml"
    path.write_text(yaml.safe_dump(merge_overrides(hopper, {"reward_net": {"masked_inputs": []}})))
    assert runner.invoke(app, ["params", "--base", str(path)]).exit_code == 0
    masked = {"reward_net": {"masked_inputs": ["servo_forces"]}}
    path.write_text(yaml.safe_dump(merge_overrides(hopper, masked)))
    for command in (["params", "--base"], ["rollout", "--checkpoints", "x", "--params"]):
        result = runner.invoke(app, [*command, str(path)])
        cli_one_line_exit_2(result, "reward_net.masked_inputs", "'Hopper-v5'")
    snake = _params_with(tmp_path, {"reward_net": {"masked_inputs": ["heading", "servo_forces"]}})
    assert runner.invoke(app, ["params", "--base", str(snake)]).exit_code == 0


def test_a_params_file_cut_off_halfway_names_the_missing_sections(tmp_path: Path) -> None:
    text = (ROOT / "params.yaml").read_text()
    path = tmp_path / "cut.yaml"
    path.write_text(text[: text.index("\npolicy:")])
    result = runner.invoke(app, ["params", "--base", str(path)])
    assert result.exit_code == 2 and "Traceback" not in result.output
    assert "policy: Field required" in result.output
    assert "controls: Field required" in result.output


def test_rl_commands_reject_missing_and_corrupt_nets_and_agents(tmp_path: Path) -> None:
    params = str(ROOT / "params.yaml")
    nets = tmp_path / "nets"
    nets.mkdir()
    (nets / "pair_0.pt").write_bytes(b"")
    base = ["train-policy", "--params", params, "--approach", "pair", "--reward-dir", str(nets)]
    result = runner.invoke(app, [*base, "--agent", "0"])
    cli_one_line_exit_2(result, "pair_0.pt")
    assert not result.output.rstrip().endswith(":")  # the reason is never blank
    result = runner.invoke(app, [*base, "--agent", "1"])
    cli_one_line_exit_2(result, "pair_1.pt", "does not exist")
    result = runner.invoke(app, [*base, "--agent", "7"])
    cli_one_line_exit_2(result, "--agent", "policy.agents")
    result = runner.invoke(app, [*base, "--agent", "-1"])
    assert result.exit_code == 2 and "--agent" in result.output  # Click's usage error
    result = runner.invoke(app, ["train-control", "--params", params, "--kind", "oracle"])
    cli_one_line_exit_2(result, "--kind")
    # a corrupt agent: the model .zip and the statistics are named
    agent = tmp_path / "agent"
    agent.mkdir()
    (agent / "ckpt_00000000.zip").write_bytes(b"junk")
    (agent / "ckpt_00000000.vecnormalize.pkl").write_bytes(b"junk")
    (agent / "agent.json").write_text("{}")
    out = tmp_path / "eval.json"
    result = runner.invoke(
        app, ["evaluate-policy", "--params", params, "--policy", str(agent), "--out", str(out)]
    )
    cli_one_line_exit_2(result, "ckpt_00000000.zip")  # read first
    assert not out.exists()
    demos = tmp_path / "demos.npz"
    result = runner.invoke(
        app, ["rollout", "--params", params, "--checkpoints", str(agent), "--out", str(demos)]
    )
    cli_one_line_exit_2(result, "ckpt_00000000")
    assert not demos.exists()
    result = runner.invoke(
        app,
        [
            "probe",
            "--params",
            params,
            "--demonstrations",
            str(tmp_path / "none.npz"),
            "--out",
            str(tmp_path / "p.csv"),
        ],
    )
    cli_one_line_exit_2(result, "none.npz")


def test_gait_command_prints_the_episode() -> None:
    result = runner.invoke(app, ["gait", "--steps", "200", "--seed", "1"])
    assert result.exit_code == 0, result.output
    assert "distance" in result.output and "return" in result.output
    bad = runner.invoke(app, ["gait", "--target-velocity", "-1"])
    assert bad.exit_code == 2 and "target_velocity" in bad.output  # Click's usage error


def test_load_params_errors(tmp_path: Path) -> None:
    import pytest

    for text, expected in (("a: [1, 2", "not valid YAML"), ("- a list", "mapping of sections")):
        path = tmp_path / "p.yaml"
        path.write_text(text)
        with pytest.raises(ConfigError, match=expected):
            load_params(path)
    with pytest.raises(ConfigError, match="does not exist"):
        load_params(tmp_path / "missing.yaml")


def test_validating_params_imports_no_torch_sb3_or_mujoco() -> None:
    import subprocess
    import sys

    code = (
        "import sys; import snake_trex.config as c; c.load_params(sys.argv[1]); "
        "print(sorted(m for m in ('torch', 'stable_baselines3', 'mujoco') if m in sys.modules))"
    )
    out = subprocess.run(
        [sys.executable, "-c", code, str(ROOT / "params.yaml")],
        capture_output=True,
        text=True,
        check=True,
    )
    assert out.stdout.strip() == "[]"


def test_validation_models_carry_no_values_of_their_own() -> None:
    from pydantic import BaseModel

    from snake_trex import config

    models = [v for v in vars(config).values() if isinstance(v, type) and issubclass(v, BaseModel)]
    # None is "absent" (a key only the snake has, refused for a standard task), no value
    with_defaults = {
        f"{m.__name__}.{name}"
        for m in models
        for name, field in m.model_fields.items()
        if not field.is_required() and name != "eval_batch_size" and field.default is not None
    }
    assert with_defaults == set(), with_defaults


def test_bad_cli_options_exit_2_without_traceback(tmp_path: Path) -> None:
    cases = [
        ("--seed", ["gait", "--seed", "-1"]),
        ("--seed", ["gait", "--seed", "99999999999999999999"]),
        ("--seed", ["demonstrate", "--seed", "-1", "--out", str(tmp_path / "ck")]),
        ("--seed", ["rollout", "--seed", "-1"]),
        ("--seed", ["train-reward", "--approach", "pair", "--seed", "-1", "--out", "x"]),
        ("--agent", ["train-policy", "--approach", "pair", "--agent", "-1"]),
        ("--jobs", ["run-pipeline", "--jobs", "0"]),
        ("--root", ["run-pipeline", "--root", str(tmp_path / "nonexistent")]),
    ]
    for option, args in cases:
        result = runner.invoke(app, args)
        assert result.exit_code == 2, args
        assert "Traceback" not in result.output and option in result.output, result.output
    assert not (tmp_path / "ck.partial").exists()
    result = runner.invoke(app, ["run-pipeline", "--root", str(tmp_path)])
    cli_one_line_exit_2(result, "no dvc.yaml")


@pytest.mark.xfail(
    strict=True,
    reason="known defect: Click's usage errors (an option's type or range) print four lines "
    "(Usage, Try --help, a blank line, Error); the fix is in snake_trex.cli, a dep of every "
    "stage, so it would make every finished stage of the calibration re-run stale",
)
@pytest.mark.parametrize(
    ("option", "args"),
    [
        ("--seed", ["gait", "--seed", "-1"]),
        ("--agent", ["train-policy", "--approach", "pair", "--agent", "-1"]),
        ("--jobs", ["run-pipeline", "--jobs", "0"]),
    ],
)
def test_a_bad_cli_option_is_one_line(option: str, args: list[str]) -> None:
    cli_one_line_exit_2(runner.invoke(app, args), option)


def test_version_and_help_that_explains() -> None:
    from snake_trex import __version__

    result = runner.invoke(app, ["--version"])
    assert result.exit_code == 0 and __version__ in result.output
    text = runner.invoke(app, ["compare-tables", "--help"]).output
    for word in ("pass", "fail", "missing", "report", "Exit codes", "--format"):
        assert word in text
    assert "<bool>" not in text


def test_outputs_keep_the_users_umask(tmp_path: Path) -> None:
    import os

    from snake_trex.io import atomic_write_text

    old = os.umask(0o022)
    try:
        atomic_write_text(tmp_path / "a.txt", "x")
        assert (tmp_path / "a.txt").stat().st_mode & 0o777 == 0o644
        os.umask(0o077)
        atomic_write_text(tmp_path / "b.txt", "x")
        assert (tmp_path / "b.txt").stat().st_mode & 0o777 == 0o600
    finally:
        os.umask(old)


# Keys whose values must be positive (> 0) integers, and finite non-negative floats.
_POSITIVE_INTS = [
    ("env", "episode_length"),
    ("demonstrator", "total_timesteps"),
    ("demonstrator", "checkpoint_every"),
    ("rollout", "steps"),
    ("data", "n_sub"),
    ("data", "sub_len"),
    ("reward_net", "epochs"),
    ("policy", "n_epochs"),
]
_FINITE_FLOATS = [
    ("rollout", "target_velocity"),
    ("policy", "ctrl_cost"),
    ("policy", "min_distance"),
    ("reward_net", "weight_decay"),
    ("env", "a1"),
    ("selection", "confidence"),
]


def test_params_property_every_bad_value_names_its_key() -> None:
    from hypothesis import given
    from hypothesis import strategies as st

    from snake_trex.config import parse_params

    base = read_yaml(ROOT / "params.yaml")

    @given(
        st.one_of(
            st.tuples(st.sampled_from(_POSITIVE_INTS), st.integers(max_value=0)),
            st.tuples(
                st.sampled_from(_FINITE_FLOATS),
                st.sampled_from([float("nan"), float("inf"), -float("inf"), -1.0]),
            ),
            st.tuples(st.sampled_from(_POSITIVE_INTS + _FINITE_FLOATS), st.text(max_size=3)),
        )
    )
    def check(case: tuple[tuple[str, str], object]) -> None:
        (section, key), value = case
        data = merge_overrides(base, {section: {key: value}})
        try:
            parse_params(data, "p.yaml")
        except ConfigError as err:
            assert f"p.yaml: {section}.{key}:" in str(err)
        else:
            raise AssertionError(f"{section}.{key} = {value!r} was accepted")

    check()


@pytest.mark.parametrize(
    ("section", "key", "value"),
    [
        ("env", "episode_length", "1"),  # hypothesis found both: lax mode read them as 1
        ("demonstrator", "total_timesteps", "1"),
        ("rollout", "target_velocity", "0.1"),
        ("policy", "n_epochs", 10.0),
        ("rollout", "deterministic", 0),
        ("policy", "agents", ["0", 1]),
    ],
)
def test_params_quoted_numbers_and_wrong_types_are_refused(section, key, value) -> None:
    """Strict types: the YAML's types are the record, so "1" is no int and 0 no bool."""
    from snake_trex.config import parse_params

    data = merge_overrides(read_yaml(ROOT / "params.yaml"), {section: {key: value}})
    with pytest.raises(ConfigError, match=rf"^p\.yaml: {section}\.{key}(\.\d+)?: "):
        parse_params(data, "p.yaml")


def test_unreadable_yaml_files_exit_2_naming_the_file(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from snake_trex.io import YamlError
    from snake_trex.io import read_yaml as io_read_yaml

    latin1 = tmp_path / "latin1.yaml"
    latin1.write_bytes("env:\n  name: d\xe9mo\n".encode("latin-1"))
    listed = tmp_path / "list.yaml"
    listed.write_text("- a list\n")
    cases = [
        ("latin1.yaml: not UTF-8", ["params", "--base", str(latin1)]),
        ("is a directory", ["params", "--base", str(tmp_path)]),
        ("latin1.yaml: not UTF-8", ["params", "--overlay", str(latin1)]),
        ("list.yaml: top level must be a mapping", ["params", "--overlay", str(listed)]),
        (
            "list.yaml: top level must be a mapping",
            ["params", "--base", str(listed), "--overlay", str(ROOT / "params" / "smoke.yaml")],
        ),
        ("latin1.yaml: not UTF-8", ["rollout", "--params", str(latin1)]),
        ("is a directory", ["rollout", "--params", str(tmp_path)]),
    ]
    for expected, args in cases:
        cli_one_line_exit_2(runner.invoke(app, args), expected, prefix="error: ")
    (tmp_path / "dvc.lock").write_bytes(latin1.read_bytes())
    result = runner.invoke(app, ["verify-results", "--root", str(tmp_path)])
    cli_one_line_exit_2(result, "dvc.lock: not UTF-8")

    # a file the user may not read (chmod 000 does not stop root: simulate it)
    def refuse(self: Path, *args: object, **kwargs: object) -> str:
        raise PermissionError(13, "Permission denied", str(self))

    monkeypatch.setattr(Path, "read_text", refuse)
    with pytest.raises(YamlError, match=r"list\.yaml: cannot read \(Permission denied\)"):
        io_read_yaml(listed)


def test_probe_can_skip_the_agents(tmp_path: Path) -> None:
    import numpy as np

    from snake_trex.preference.prefnet import PrefNet, save_prefnet
    from snake_trex.preference.trajectories import save_trajectories
    from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories

    help_text = runner.invoke(app, ["probe", "--help"]).output
    assert "--skip-agents" in help_text and "skip: none" not in help_text
    smoke = read_yaml(ROOT / "params" / "smoke.yaml")
    params = _params_with(tmp_path, merge_overrides(smoke, {"rollout": {"steps": 21}}))
    p = load_params(params)
    demos = tmp_path / "demos.npz"
    n = p.data.n_train + p.data.n_test
    config = SyntheticConfig(n_trajectories=n, length=21)
    save_trajectories(demos, make_trajectories(config, np.random.default_rng(0)))
    nets = tmp_path / "nets"
    for approach in p.reward_net.approaches:
        for seed in p.reward_net.seeds:
            save_prefnet(nets / f"{approach}_{seed}.pt", PrefNet())
    out = tmp_path / "probe.csv"
    args = ["probe", "--params", str(params), "--demonstrations", str(demos)]
    args += ["--reward-dir", str(nets), "--policy-dir", str(tmp_path / "no_agents")]
    result = runner.invoke(app, [*args, "--out", str(out)])
    cli_one_line_exit_2(result, "no_agents")
    assert not out.exists()
    result = runner.invoke(app, [*args, "--skip-agents", "--out", str(out)])
    assert result.exit_code == 0, result.output
    behaviours = {line.split(",")[1] for line in out.read_text().splitlines()[1:]}
    assert {"zero_action", "gait_forward", "demo_best"} <= behaviours
    assert not any(b.startswith("agent:") for b in behaviours)


# ------------------------------------------------------------------ D-REX (issue 20)


def _params_file(tmp_path: Path, name: str, overrides: dict, smoke: bool = True) -> Path:
    """params.yaml (with the smoke profile) and ``overrides``, written to ``name``."""
    data = read_yaml(ROOT / "params.yaml")
    if smoke:
        data = merge_overrides(data, read_yaml(ROOT / "params" / "smoke.yaml"))
    path = tmp_path / name
    path.write_text(yaml.safe_dump(merge_overrides(data, overrides)))
    return path


def _noise_file(path: Path, levels: list[float], length: int = 30, task: str = "snake") -> Path:
    """Synthetic noise roll-outs (two per level) saved as ``repro rollout-noise`` does."""
    import dataclasses

    import numpy as np

    from snake_trex.preference.trajectories import save_trajectories
    from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories

    trajs = make_trajectories(
        SyntheticConfig(n_trajectories=2 * len(levels), length=length, timestep_spacing=1),
        np.random.default_rng(0),
    )
    noisy = [dataclasses.replace(t, noise=levels[i // 2]) for i, t in enumerate(trajs)]
    if task != "snake":
        noisy = [dataclasses.replace(t, power_reward=None) for t in noisy]
    save_trajectories(path, noisy, task=task)
    return path


def _checkpoint_demonstrations(path: Path, params: Path) -> Path:
    import numpy as np

    from snake_trex.preference.trajectories import save_trajectories
    from snake_trex.testing.synthetic import SyntheticConfig, make_trajectories

    p = load_params(params)
    config = SyntheticConfig(n_trajectories=p.data.n_train + p.data.n_test, length=p.rollout.steps)
    save_trajectories(path, make_trajectories(config, np.random.default_rng(1)))
    return path


def _tiny_checkpoints(directory: Path) -> None:
    """Two untrained demonstrator checkpoints of the smoke profile's snake (no training)."""
    from stable_baselines3.common.vec_env import VecNormalize

    from snake_trex.rl.checkpoints import save_checkpoint
    from snake_trex.rl.ppo import make_ppo, make_vec_env
    from snake_trex.testing.params import ppo_config

    config = ppo_config("demonstrator", n_steps_total=512, n_envs=4, batch_size=128)
    venv = VecNormalize(make_vec_env(4, {"episode_length": 100}), norm_reward=False)
    for timestep, seed in ((1000, 0), (2000, 1)):
        save_checkpoint(make_ppo(venv, config, seed), venv, directory, timestep)


def test_noise_parameters_name_the_key(tmp_path: Path) -> None:
    cases = [
        ("noise_rollout.levels", {"noise_rollout": {"levels": [0.0, 1.5]}}),
        ("noise_rollout.levels", {"noise_rollout": {"levels": [0.0, float("nan")]}}),
        ("noise_rollout.levels", {"noise_rollout": {"levels": [0.1, 0.1]}}),
        ("noise_rollout.levels", {"noise_rollout": {"levels": [0.5]}}),
        ("noise_rollout.levels", {"noise_rollout": {"levels": ["0.5", 0.1]}}),
        ("noise_rollout.episodes_per_level", {"noise_rollout": {"episodes_per_level": 0}}),
        ("noise_rollout.seed", {"noise_rollout": {"seed": -1}}),
        ("noise_rollout.steps", {"noise_rollout": {"steps": 10}}),  # rollout's, not its own
        ("reward_net.demonstrations", {"reward_net": {"demonstrations": "human"}}),
        ("reward_net.noise_margin", {"reward_net": {"noise_margin": 1.0}}),
        ("reward_net.noise_margin", {"reward_net": {"noise_margin": -0.1}}),
        (
            "reward_net.noise_margin",  # no two levels that far apart
            {
                "reward_net": {"demonstrations": "mixed", "noise_margin": 0.5},
                "noise_rollout": {"levels": [0.0, 0.2, 0.4]},
            },
        ),
    ]
    for key, overrides in cases:
        path = _params_file(tmp_path, "p.yaml", overrides, smoke=False)
        for args in (["params", "--base", str(path)], ["rollout-noise", "--params", str(path)]):
            result = runner.invoke(app, args)
            assert result.exit_code == 2, (key, args, result.output)
            assert f"{key}" in result.output and "Traceback" not in result.output, result.output
    # the thesis' setting uses no noise levels: a margin wider than their range is no error
    narrow = {"reward_net": {"noise_margin": 0.5}, "noise_rollout": {"levels": [0.0, 0.2]}}
    path = _params_file(tmp_path, "p.yaml", narrow, smoke=False)
    assert runner.invoke(app, ["params", "--base", str(path)]).exit_code == 0
    p = load_params(ROOT / "params.yaml")
    assert p.reward_net.demonstrations == "checkpoints"  # the thesis
    assert len(p.noise_rollout.levels) == 20 and p.noise_rollout.episodes_per_level == 5


def test_train_reward_refuses_missing_and_bad_noise_demonstrations(tmp_path: Path) -> None:
    noise_params = _params_file(tmp_path, "noise.yaml", {"reward_net": {"demonstrations": "noise"}})
    thesis_params = _params_file(tmp_path, "thesis.yaml", {})
    triplet_params = _params_file(
        tmp_path, "triplet.yaml", {"reward_net": {"demonstrations": "mixed", "noise_margin": 0.6}}
    )
    demos = _checkpoint_demonstrations(tmp_path / "demos.npz", thesis_params)
    good = _noise_file(tmp_path / "noise.npz", [0.0, 0.5, 1.0])
    out, metrics = tmp_path / "net.pt", tmp_path / "m.json"
    out.write_text("old net")
    metrics.write_text("old metrics")
    cases = [
        # (params, approach, extra options, what the one line names)
        (noise_params, "pair", [], "--noise-demonstrations: required when"),
        (noise_params, "pair", ["--noise-demonstrations", str(tmp_path / "no.npz")], "no.npz"),
        (
            noise_params,
            "pair",
            [
                "--noise-demonstrations",
                str(_noise_file(tmp_path / "hop.npz", [0.0, 1.0], task="Hopper-v5")),
            ],
            "hop.npz: trajectories of task 'Hopper-v5'",
        ),
        (
            noise_params,
            "pair",
            ["--noise-demonstrations", str(demos)],
            "demos.npz: 9 of 9 trajectories have no noise level",  # the smoke's 6 + 3
        ),
        (
            noise_params,
            "pair",
            ["--noise-demonstrations", str(_noise_file(tmp_path / "close.npz", [0.0, 0.1, 0.2]))],
            "close.npz: noise levels",
        ),
        (
            triplet_params,
            "triplet",
            ["--noise-demonstrations", str(good)],
            "noise.npz: noise levels",
        ),
        (
            noise_params,
            "pair",
            [
                "--noise-demonstrations",
                str(_noise_file(tmp_path / "short.npz", [0.0, 1.0], length=20)),
            ],
            "short.npz: roll-outs of 20 steps, too short for data.sub_len 20",
        ),
        (
            _params_file(tmp_path, "mixed.yaml", {"reward_net": {"demonstrations": "mixed"}}),
            "pair",
            ["--noise-demonstrations", str(good), "--demonstrations", str(tmp_path / "none.npz")],
            "none.npz",
        ),
    ]
    for params, approach, extra, expected in cases:
        args = ["train-reward", "--params", str(params), "--approach", approach, "--seed", "0"]
        args += [
            "--demonstrations",
            str(demos),
            *extra,
            "--out",
            str(out),
            "--metrics",
            str(metrics),
        ]
        cli_one_line_exit_2(runner.invoke(app, args), expected, prefix="error: ")
        assert out.read_text() == "old net" and metrics.read_text() == "old metrics"


def test_rollout_noise_refuses_missing_and_corrupt_checkpoints(tmp_path: Path) -> None:
    out = tmp_path / "noise.npz"
    base = ["rollout-noise", "--params", str(ROOT / "params.yaml"), "--out", str(out)]
    result = runner.invoke(app, [*base, "--checkpoints", str(tmp_path / "none")])
    cli_one_line_exit_2(result, "none: checkpoint directory does not exist")
    empty = tmp_path / "empty"
    empty.mkdir()
    result = runner.invoke(app, [*base, "--checkpoints", str(empty)])
    cli_one_line_exit_2(result, "no checkpoints found")
    corrupt = tmp_path / "corrupt"
    corrupt.mkdir()
    (corrupt / "ckpt_00001000.zip").write_bytes(b"junk")
    (corrupt / "ckpt_00001000.vecnormalize.pkl").write_bytes(b"junk")
    result = runner.invoke(app, [*base, "--checkpoints", str(corrupt)])
    cli_one_line_exit_2(result, "ckpt_00001000.zip")
    assert not out.exists()


def test_drex_end_to_end_noise_rollouts_then_reward_nets(tmp_path: Path) -> None:
    """`repro rollout-noise` on a tiny checkpoint directory, then `repro train-reward
    --noise-demonstrations` with reward_net.demonstrations noise and mixed."""
    import json
    import math

    from snake_trex.preference.prefnet import load_prefnet
    from snake_trex.preference.trajectories import load_trajectories

    ckpts = tmp_path / "checkpoints"
    _tiny_checkpoints(ckpts)
    settings = {
        "rollout": {"steps": 30, "workers": 1},
        "noise_rollout": {"levels": [0.0, 0.5, 1.0], "episodes_per_level": 2},
        "data": {"sub_len": 10},
        "reward_net": {"demonstrations": "noise", "epochs": 1},
    }
    params = _params_file(tmp_path, "noise.yaml", settings)
    out, summary = tmp_path / "noise.npz", tmp_path / "noise.json"
    args = ["rollout-noise", "--params", str(params), "--checkpoints", str(ckpts)]
    result = runner.invoke(
        app, [*args, "--out", str(out), "--summary", str(summary), "--no-progress"]
    )
    assert result.exit_code == 0, result.output
    assert "6 noise roll-outs of checkpoint 2000" in result.output
    trajs = load_trajectories(out, "snake")
    assert [t.timestep for t in trajs] == [0, 1, 2, 3, 4, 5]
    assert [t.noise for t in trajs] == [0.0, 0.0, 0.5, 0.5, 1.0, 1.0]
    assert {t.length for t in trajs} == {30}
    record = json.loads(summary.read_text())
    assert record["checkpoint_timestep"] == 2000 and record["noise"] == [t.noise for t in trajs]
    assert record["provenance"]["stage"] == "rollout_noise" and len(record["power_reward"]) == 6
    again = tmp_path / "again.npz"
    assert runner.invoke(app, [*args, "--out", str(again), "--no-progress"]).exit_code == 0
    assert again.read_bytes() == out.read_bytes()  # same params and seed: same bytes

    def train(params: Path, approach: str, name: str) -> dict:
        cmd = ["train-reward", "--params", str(params), "--approach", approach, "--seed", "0"]
        cmd += ["--demonstrations", str(demos), "--noise-demonstrations", str(out)]
        cmd += ["--out", str(tmp_path / f"{name}.pt"), "--metrics", str(tmp_path / f"{name}.json")]
        result = runner.invoke(app, [*cmd, "--no-progress"])
        assert result.exit_code == 0, result.output
        load_prefnet(tmp_path / f"{name}.pt", obs_dim=27)
        return json.loads((tmp_path / f"{name}.json").read_text())

    demos = tmp_path / "unused.npz"  # noise: the checkpoints' demonstrations are not read
    noise = train(params, "pair", "noise")
    assert noise["demonstrations"] == "noise" and noise["n_tuples_per_family"] == {"noise": 30}
    assert noise["n_tuples"] == 30 == math.ceil(6 * 10 / 2)
    mixed_params = _params_file(
        tmp_path,
        "mixed.yaml",
        merge_overrides(settings, {"reward_net": {"demonstrations": "mixed"}}),
    )
    demos = _checkpoint_demonstrations(tmp_path / "demos.npz", mixed_params)
    mixed = train(mixed_params, "triplet", "mixed")
    # the smoke's 6 training demonstrations x 10 snippets, in triplets
    assert mixed["n_tuples_per_family"] == {"checkpoints": math.ceil(6 * 10 / 3), "noise": 20}
    assert mixed["n_tuples"] == 20 + 20 and mixed["tuple_size"] == 3
    # checkpoints: the noise file (a study pipeline passes it to every variant) is not read
    thesis = merge_overrides(settings, {"reward_net": {"demonstrations": "checkpoints"}})
    thesis_params = _params_file(tmp_path, "thesis.yaml", thesis)
    with_file = train(thesis_params, "pair", "with_file")
    out.write_bytes(b"not read")
    train(thesis_params, "pair", "without")
    assert with_file["n_tuples_per_family"] == {"checkpoints": math.ceil(6 * 10 / 2)}
    assert (tmp_path / "with_file.pt").read_bytes() == (tmp_path / "without.pt").read_bytes()


# ------------------------------------------------------------------ a task without x


NO_X_COMMANDS = {  # each command that makes environments, and the output it must not write
    "demonstrate": (["--out", "{tmp}/out"], "out"),
    "rollout": (["--checkpoints", "{tmp}/ckpts", "--out", "{tmp}/out.npz"], "out.npz"),
    "rollout-noise": (["--checkpoints", "{tmp}/ckpts", "--out", "{tmp}/out.npz"], "out.npz"),
    "train-policy": (
        ["--approach", "trex_pair", "--agent", "0", "--reward-dir", "{tmp}/none", "--out",
         "{tmp}/out"],
        "out",
    ),
    "train-control": (["--kind", "ground_truth", "--out", "{tmp}/out"], "out"),
    "evaluate-policy": (["--policy", "{tmp}/ckpts", "--out", "{tmp}/out.json"], "out.json"),
}  # fmt: skip


@pytest.mark.parametrize("command", list(NO_X_COMMANDS))
def test_a_task_without_x_position_stops_every_command_that_makes_envs(
    tmp_path: Path, command: str
) -> None:
    """Caught where the command makes its environments (no pre-check): one line, exit 2,
    before any training, roll-out or output, and before the checkpoints (junk) are read."""
    overrides = {"env": {"task": "Reacher-v5"}, "rollout": {"workers": 1}}
    hopper = read_yaml(ROOT / "calibration" / "params" / "hopper_trex.yaml")
    params = tmp_path / "reacher.yaml"
    params.write_text(yaml.safe_dump(merge_overrides(hopper, overrides)))
    (tmp_path / "ckpts").mkdir()
    for name in ("ckpt_00001000.zip", "ckpt_00001000.vecnormalize.pkl"):
        (tmp_path / "ckpts" / name).write_bytes(b"junk")
    (tmp_path / "ckpts" / "agent.json").write_text("{}")
    options, output = NO_X_COMMANDS[command]
    args = [a.format(tmp=tmp_path) for a in options]
    result = runner.invoke(app, [command, "--params", str(params), *args])
    assert result.exit_code == 2, result.output
    assert result.output == "error: env.task: task 'Reacher-v5' has no x position\n"
    assert not (tmp_path / output).exists() and not (tmp_path / "out.partial").exists()
