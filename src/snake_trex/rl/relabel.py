"""Relabelling rounds during an agent's training (issue 20 (h); beyond the thesis).

The agent trains on R̂ as in section 5.2, but its 1 M timesteps are cut into
``rounds + 1`` blocks. After each block but the last, one round:

1. the agent's current policy (its sampled actions, its current observation
   normalisation) is rolled out for ``episodes_per_round`` episodes of Λ steps at the
   demonstrations' target velocity;
2. the scripted teacher labels ``pairs_per_round`` pairs of one snippet of those
   roll-outs and one of a training demonstration by their ground-truth return
   (:func:`snake_trex.preference.relabel.teacher_pairs`);
3. every net of the agent's R̂ goes on training
   (:func:`~snake_trex.preference.training.fine_tune_prefnet`) on its own offline
   tuples (the ones it was trained on, rebuilt from its seed) plus all the teacher's
   pairs so far, for ``epochs`` epochs;
4. the agent goes on with the updated R̂, the same PPO state and the same running
   statistics (observation and reward normalisation).

The snippets' steps hold what the nets read (``reward_net.inputs``): the agent's
roll-outs record their actions and episode starts as the demonstrations do.

This is one agent continued across rounds, as online preference learning does (not a
fresh agent per round). The label budget is ``rounds * pairs_per_round``. Each round's
record (:attr:`RelabelCallback.records`) holds what the agent did (its roll-outs'
distance and true return), what the nets thought of it before the update (their
agreement with the teacher, the agent's learned advantage per state over the
demonstrations) and the fine-tuning's accuracy.

A round runs when a PPO batch ends at or past its boundary ``total * (i + 1) // (rounds + 1)``,
so the rounds follow the same batches for the same seed: same inputs, same bytes.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback

from snake_trex.envs.tasks import make_task_env
from snake_trex.preference.approaches import PreferenceDataset
from snake_trex.preference.losses import tuple_correct
from snake_trex.preference.noise_ranking import concatenate
from snake_trex.preference.relabel import agent_preferred_share, is_agent, teacher_pairs
from snake_trex.preference.train_config import TrainConfig
from snake_trex.preference.training import fine_tune_prefnet
from snake_trex.preference.trajectories import Trajectory
from snake_trex.rl.actor import NumpyGaussianActor
from snake_trex.rl.learned_reward import LearnedReward
from snake_trex.rl.rollout import RolloutSettings, rollout

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class RelabelSettings:
    """The ``relabel`` section of ``params.yaml`` (issue 20 (h))."""

    rounds: int
    pairs_per_round: int
    episodes_per_round: int
    epochs: int
    seed: int

    def boundaries(self, total_timesteps: int) -> list[int]:
        """The timesteps after which the rounds run: ``rounds + 1`` equal blocks."""
        return [total_timesteps * (i + 1) // (self.rounds + 1) for i in range(self.rounds)]


def teacher_agreement(snippet_returns: np.ndarray, labels: np.ndarray) -> float:
    """Share of the teacher's pairs a net already orders as the teacher does, from the
    net's ĝ of every member (:func:`~snake_trex.preference.losses.tuple_correct`)."""
    correct = tuple_correct(torch.from_numpy(snippet_returns), torch.from_numpy(labels))
    return float(correct.double().mean())


class RelabelCallback(BaseCallback):
    """The relabelling rounds (module docstring) as an SB3 callback of the agent's PPO."""

    def __init__(
        self,
        reward: LearnedReward,
        offline: Sequence[PreferenceDataset],
        demonstrations: Sequence[Trajectory],
        settings: RelabelSettings,
        train_config: TrainConfig,
        sub_len: int,
        rollout_settings: RolloutSettings,
        total_timesteps: int,
        env_kwargs: dict | None = None,
    ) -> None:
        super().__init__()
        if len(offline) != len(reward.nets):
            raise ValueError(f"offline: one dataset per net, got {len(offline)}")
        if not demonstrations:
            raise ValueError("demonstrations: the teacher needs demonstration snippets")
        self.reward = reward
        self.offline = list(offline)
        self.demonstrations = list(demonstrations)
        self.settings = settings
        self.train_config = train_config
        self.sub_len = sub_len
        self.rollout_settings = replace(rollout_settings, deterministic=False)
        self.env_kwargs = dict(env_kwargs or {})
        self.boundaries = settings.boundaries(total_timesteps)
        self.rng = np.random.default_rng(settings.seed)
        self.labels: list[PreferenceDataset] = []
        self.records: list[dict] = []
        self._env = None

    def _on_step(self) -> bool:
        return True

    def _on_rollout_end(self) -> None:
        while len(self.records) < len(self.boundaries) and (
            self.num_timesteps >= self.boundaries[len(self.records)]
        ):
            self.records.append(self.relabel_round())

    def _agent_rollouts(self) -> list[Trajectory]:
        if self._env is None:
            self._env = make_task_env(**self.env_kwargs)
        actor = NumpyGaussianActor.from_sb3(self.model, self.model.get_vec_normalize_env())
        seeds = self.rng.integers(0, 2**31, size=self.settings.episodes_per_round)
        return [
            rollout(
                actor,
                self._env,
                replace(self.rollout_settings, seed=int(s)),
                self.num_timesteps,
                int(s),
            )
            for s in seeds
        ]

    def relabel_round(self) -> dict:
        """One round (module docstring, steps 1-3) and its record."""
        agent = self._agent_rollouts()
        pairs, returns = teacher_pairs(
            agent,
            self.demonstrations,
            self.settings.pairs_per_round,
            self.sub_len,
            self.rng,
            inputs=self.reward.inputs,
        )
        agent_member = is_agent(pairs)
        flat = pairs.states.reshape(-1, pairs.states.shape[-1])
        outputs = self.reward.net_outputs(flat).reshape(
            len(self.reward.nets), *agent_member.shape, -1
        )
        advantage = [
            float(o[agent_member].mean() - o[~agent_member].mean()) for o in outputs
        ]  # r̂ per step: agent's snippets minus the demonstrations'
        agreement = [teacher_agreement(o.sum(-1), pairs.labels) for o in outputs]  # ĝ = Σ r̂
        self.labels.append(pairs)
        histories = []
        for net, offline in zip(self.reward.nets, self.offline, strict=True):
            data = offline
            for labels in self.labels:  # pools: the net's offline pool, then each round's
                data = concatenate(data, labels, int(data.members.max()) + 1)
            seed = int(self.rng.integers(0, 2**31))
            histories.append(
                fine_tune_prefnet(net, data, self.train_config, self.settings.epochs, seed)
            )
        self.reward.refresh()
        record = {
            "round": len(self.records),
            "timestep": int(self.num_timesteps),
            "labels_total": int(sum(len(d) for d in self.labels)),
            "agent_distance_mean": float(np.mean([t.cumulative_distance for t in agent])),
            "agent_return_mean": float(np.mean([t.cumulative_reward for t in agent])),
            "agent_snippet_return_mean": float(returns[agent_member].mean()),
            "demonstration_snippet_return_mean": float(returns[~agent_member].mean()),
            "agent_preferred_share": agent_preferred_share(pairs),
            "teacher_agreement_before": agreement,
            "learned_advantage_before": advantage,
            "fine_tune_val_accuracy": [h.val_accuracy[-1] for h in histories],
        }
        log.info(
            "relabel round %d at %d steps: agent %.2f m, teacher prefers agent in %.0f %%, "
            "nets agreed %s",
            record["round"],
            record["timestep"],
            record["agent_distance_mean"],
            100 * record["agent_preferred_share"],
            ", ".join(f"{a:.2f}" for a in agreement),
        )
        return record
