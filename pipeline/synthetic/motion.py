"""Seeded simulator of the human-human pick-and-place experiments (Sections 4.1-4.4).

It writes the four motion-log tables of docs/real_data.md (samples, blocks, picks,
participants) for the individual experiment (15 participants per condition) and the dyadic
one (12 dyads per condition). It is a model of the experiments, not of their results:

- a wrist path is a sum of minimum-jerk submovements (Flash & Hogan 1985), each lasting a
  Fitts'-law time (Shannon form, MacKenzie 1992) scaled by a per-participant speed, with a
  small sideways bow and a lift while carrying; an aborted reach (a change of mind, a yield)
  is a second submovement superposed on the first (Flash & Henis 1991), so paths stay smooth;
- decisions follow the instructed policy with a per-participant adherence below 100 %
  (a lapse takes a uniformly drawn other block); the colour order itself is never broken;
- dyads act in a serial (turn-taking) or parallel style; in parallel, a partner's reach is
  seen after a perception delay, and when both go for one block the later-arriving agent
  yields: it re-targets or backs off and waits;
- 100 Hz samples with Gaussian marker noise and short tracking dropouts (NaN runs).

Every number that is not from the thesis is an assumption named in MotionSettings.
"""

from __future__ import annotations

import dataclasses
import heapq
from collections.abc import Mapping
from dataclasses import dataclass, field
from types import MappingProxyType

import numpy as np
import pandas as pd

from pipeline import seeds
from pipeline.motion_study import DEMOGRAPHICS, DYAD_GENDER_MIX
from pipeline.synthetic.field_decider import FieldDecider, FieldDeciderSettings
from pipeline.task_geometry import (
    AGENTS,
    BLOCK_HEIGHT_M,
    BLOCK_IDS,
    BLOCK_SIZE_M,
    COLOUR_OF_BLOCK,
    COLOUR_RULE_CONDITIONS,
    CONDITIONS,
    MOTION_CHARACTERS,
    current_colour_blocks,
    initial_layout,
    placement_order,
    rest_xy,
    segment_xy,
)

REST_HEIGHT_M = 0.02


EXPERIMENTS_INDEX = MappingProxyType({"individual": 0, "dyadic": 1})  # seed streams


@dataclass(frozen=True)
class MotionSettings:
    """The simulator's knobs. Counts and rate are the thesis's; the rest are assumptions."""

    individuals_per_condition: int = 15
    dyads_per_condition: int = 12
    rate_hz: float = 100.0
    # Mean adherence to the instructed distance rule (Beta across participants); the colour
    # condition has no distance rule, the uninstructed one a habit of reaching for the nearest,
    # at least as strong as the instructed rule (the thesis scores the Distance model higher on
    # uninstructed data than on its own test set, 87.78 vs 84.69 %: Sections 4.3, 4.8).
    adherence: dict = field(
        default_factory=lambda: {"distance": 0.9, "colour_distance": 0.9, "uninstructed": 0.92}
    )
    # Shift of a dyad's mean adherence by its style (an assumption: none by default).
    style_adherence: dict = field(default_factory=lambda: {"serial": 0.0, "parallel": 0.0})
    adherence_concentration: float = 40.0
    # Share of dyads acting in parallel; the thesis finds mostly turn-taking under Colour.
    parallel_share: dict = field(
        default_factory=lambda: {
            "distance": 0.5,
            "colour": 0.25,
            "colour_distance": 0.5,
            "uninstructed": 0.5,
        }
    )
    change_of_mind: float = 0.05  # probability that a reach starts toward another block
    wait_share: float = 0.3  # of yields: back off and wait instead of re-targeting
    marker_noise_m: float = 0.001
    dropouts_per_minute: float = 3.0
    dropout_mean_samples: float = 8.0
    fitts_a_s: float = 0.25
    fitts_b_s: float = 0.12
    speed_sd: float = 0.15  # log-SD of the per-participant speed factor
    latency_s: float = 0.35  # mean decision latency (gamma, shape 6)
    perception_delay_s: float = 0.3
    grasp_dwell_s: float = 0.25
    release_dwell_s: float = 0.2
    bow_sd: float = 0.06  # sideways bow as a fraction of the reach length
    lift_m: float = 0.06


def motion_settings(section: Mapping) -> MotionSettings:
    """MotionSettings from the config's synthetic.motion; per-condition maps are merged
    into the defaults, so a config may name only the conditions it changes."""
    defaults = MotionSettings()
    merged = {
        key: (getattr(defaults, key) | value if isinstance(value, dict) else value)
        for key, value in section.items()
    }
    return dataclasses.replace(defaults, **merged)


def _minimum_jerk(tau: np.ndarray) -> np.ndarray:
    tau = np.clip(tau, 0.0, 1.0)
    return tau**3 * (10 - 15 * tau + 6 * tau**2)


class Hand:
    """One wrist: a rest position plus superposed minimum-jerk submovements."""

    def __init__(self, rest: np.ndarray, speed: float, rng: np.random.Generator, s: MotionSettings):
        self.rest = np.array([*rest, REST_HEIGHT_M])
        self.speed, self.rng, self.s = speed, rng, s
        self.moves: list[tuple[float, float, np.ndarray, float, float]] = []
        self.free_at = 0.0

    def planned_end(self) -> np.ndarray:
        return self.rest + sum((m[2] for m in self.moves), np.zeros(3))

    def move_to(self, t0: float, target_xy: np.ndarray, height: float, lift: float = 0.0) -> float:
        """Add a submovement from the planned end to target; return its arrival time."""
        delta = np.array([*target_xy, height]) - self.planned_end()
        distance = float(np.hypot(delta[0], delta[1]))
        duration = self.speed * (
            self.s.fitts_a_s + self.s.fitts_b_s * np.log2(distance / BLOCK_SIZE_M + 1)
        )
        bow = self.rng.normal(0.0, self.s.bow_sd) * distance
        self.moves.append((t0, duration, delta, bow, lift))
        return t0 + duration

    def positions(self, t: np.ndarray) -> np.ndarray:
        """(len(t), 3) wrist positions."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        out = np.tile(self.rest, (t.size, 1))
        for t0, duration, delta, bow, lift in self.moves:
            s = _minimum_jerk((t - t0) / duration)
            bump = 4 * s * (1 - s)
            out += s[:, None] * delta
            length = np.hypot(delta[0], delta[1])
            if length > 0:
                out[:, 0] += -bow * bump * delta[1] / length
                out[:, 1] += bow * bump * delta[0] / length
            out[:, 2] += lift * np.sin(np.pi * s)
        return out

    def xy(self, t: float) -> np.ndarray:
        return self.positions(np.array([t]))[0, :2]


@dataclass
class Scene:
    """Blocks of one trial: positions, colours, what is still on the table."""

    xy: np.ndarray  # (7, 2) initial centres
    remaining: list[int]  # block ids not yet grasped

    def position(self, block: int) -> np.ndarray:
        return self.xy[block - 1]


def _candidates(condition: str, scene: Scene, available: list[int]) -> list[int]:
    """Blocks the instructed policy allows now: the current colour under a colour rule."""
    if condition in COLOUR_RULE_CONDITIONS:
        return current_colour_blocks(scene.remaining, available)
    return list(available)


def choose_block(
    condition: str,
    scene: Scene,
    available: list[int],
    hand: np.ndarray,
    adherence: float,
    rng: np.random.Generator,
) -> int | None:
    """The block a participant goes for, or None when the colour rule makes them wait."""
    candidates = _candidates(condition, scene, available)
    if not candidates:
        return None
    if condition == "colour":
        return int(rng.choice(candidates))
    distances = [np.hypot(*(scene.position(b) - hand)) for b in candidates]
    nearest = candidates[int(np.argmin(distances))]
    others = [b for b in candidates if b != nearest]
    if others and rng.random() >= adherence:
        return int(rng.choice(others))
    return nearest


class _Trial:
    """Picks and submovements of one character, for one or two hands."""

    def __init__(self, condition, character, scene, hands, adherence, rng, s, decider=None):
        self.condition, self.scene, self.hands = condition, scene, hands
        self.adherence, self.rng, self.s = adherence, rng, s
        self.segments = list(placement_order(character))
        self.picks: list[dict] = []
        self.decider = decider  # a FieldDecider: the person decides with a known DNF
        if decider is not None:
            decider.start_trial(scene.xy)

    def latency(self) -> float:
        return float(self.rng.gamma(6.0, self.s.latency_s / 6.0))

    def reach(self, agent: str, t: float, block: int, available: list[int]) -> float:
        """Start a reach at t; sometimes it begins toward another block (a change of mind)."""
        hand = self.hands[agent]
        others = [b for b in available if b != block]
        if others and self.rng.random() < self.s.change_of_mind:
            decoy = int(self.rng.choice(others))
            decoy_arrival = hand.move_to(t, self.scene.position(decoy), BLOCK_HEIGHT_M)
            t = t + self.rng.uniform(0.3, 0.6) * (decoy_arrival - t)
        return hand.move_to(t, self.scene.position(block), BLOCK_HEIGHT_M)

    def grasp_and_place(self, agent: str, block: int, t_grasp: float) -> float:
        """Carry a grasped block to the next free segment; return when the hand is free."""
        hand = self.hands[agent]
        self.scene.remaining.remove(block)
        if self.decider is not None:
            self.decider.grasped(block, t_grasp)
        segment = self.segments.pop(0)
        t_place = hand.move_to(
            t_grasp + self.s.grasp_dwell_s, segment_xy(segment), BLOCK_HEIGHT_M, self.s.lift_m
        )
        self.picks.append(
            {
                "agent": agent,
                "block_id": block,
                "t_grasp": t_grasp,
                "t_place": t_place,
                "segment": segment,
            }
        )
        hand.free_at = t_place + self.s.release_dwell_s
        return hand.free_at

    def go_home(self, agent: str, t: float) -> None:
        hand = self.hands[agent]
        hand.move_to(t, hand.rest[:2], REST_HEIGHT_M)

    def take_turn(self, agent: str, t: float) -> float:
        """After a decision latency, choose by the policy, reach, grasp and place; return
        when the hand is free again."""
        t += self.latency()
        available = list(self.scene.remaining)
        if self.decider is not None:
            block, t = self.decider.choose(t, available, self.hands[agent].xy)
        else:
            hand = self.hands[agent].xy(t)
            block = choose_block(
                self.condition, self.scene, available, hand, self.adherence[agent], self.rng
            )
        return self.grasp_and_place(agent, block, self.reach(agent, t, block, available))

    def run_alone(self, agent: str = "p1") -> int:
        t = 0.0
        for _ in range(len(self.segments)):
            t = self.take_turn(agent, t)
        self.go_home(agent, t + self.latency())
        return 0

    def run_serial(self) -> int:
        """Turn-taking: each waits until the partner has placed its block."""
        agent = AGENTS[int(self.rng.integers(2))]
        t = 0.0
        for _ in range(len(self.segments)):
            t = self.take_turn(agent, t)
            agent = AGENTS[1 - AGENTS.index(agent)]
        for a in AGENTS:
            self.go_home(a, max(t, self.hands[a].free_at) + self.latency())
        return 0

    def run_parallel(self) -> int:
        """Both act at once; a conflict (both reaching for one block) makes the slower yield.

        Returns the number of conflicts.
        """
        events: list[tuple[float, int, str, str, int]] = []
        claims: dict[str, tuple[int, float, float, int] | None] = {a: None for a in AGENTS}
        counter = iter(range(10**9))
        conflicts = 0
        excluded: dict[str, set[int]] = {a: set() for a in AGENTS}

        def schedule(t, kind, agent, payload=0):
            heapq.heappush(events, (t, next(counter), kind, agent, payload))

        for a in AGENTS:
            schedule(self.latency(), "decide", a)
        while events:
            t, _, kind, agent, payload = heapq.heappop(events)
            partner = AGENTS[1 - AGENTS.index(agent)]
            if kind == "grasp":
                claim = claims[agent]
                if claim is None or claim[3] != payload:
                    continue  # a cancelled reach
                claims[agent] = None
                free = self.grasp_and_place(agent, claim[0], t)
                schedule(free + self.latency(), "decide", agent)
                continue
            seen = claims[partner]
            if len(self.segments) - (seen is not None) <= 0:
                self.go_home(agent, t)  # the character is complete, or the partner is finishing it
                continue
            known = {seen[0]} if seen and seen[1] <= t - self.s.perception_delay_s else set()
            available = [b for b in self.scene.remaining if b not in known | excluded[agent]]
            excluded[agent] = set()
            block = choose_block(
                self.condition,
                self.scene,
                available,
                self.hands[agent].xy(t),
                self.adherence[agent],
                self.rng,
            )
            if block is None:
                wake = seen[2] if seen else t + self.latency()
                schedule(wake + self.latency(), "decide", agent)
                continue
            arrival = self.reach(agent, t, block, available)
            claims[agent] = (block, t, arrival, next(counter))
            schedule(arrival, "grasp", agent, claims[agent][3])
            if seen and seen[0] == block:
                conflicts += 1
                slower, faster = (agent, partner) if arrival >= seen[2] else (partner, agent)
                t_yield = min(max(t, seen[1]) + self.s.perception_delay_s, claims[faster][2])
                self.yield_to(slower, faster, claims, t_yield, schedule, excluded)
        return conflicts

    def yield_to(self, slower, faster, claims, t_yield, schedule, excluded) -> None:
        """The later-arriving agent gives the block up: re-target now, or back off and wait."""
        block = claims[slower][0]
        claims[slower] = None
        excluded[slower] = {block}
        if self.rng.random() < self.s.wait_share:
            hand = self.hands[slower]
            halfway = (self.scene.position(block) + hand.rest[:2]) / 2
            hand.move_to(t_yield, halfway, BLOCK_HEIGHT_M + 0.05)
            schedule(claims[faster][2] + self.latency(), "decide", slower)
        else:
            schedule(t_yield, "decide", slower)


def _beta(mean: float, concentration: float, size: int, rng: np.random.Generator) -> np.ndarray:
    if mean >= 1.0:  # a condition without a distance rule
        return np.ones(size)
    return rng.beta(mean * concentration, (1 - mean) * concentration, size)


def _standardised(rng, n, summary, shift=None) -> np.ndarray:
    """Draws with the summary's exact min and max and (before rounding) its mean and SD.

    The extremes go to the lowest and highest draw; the rest are mapped affinely so that
    the whole sample has the reported mean and SD (ddof=1). Three people or fewer are
    plain draws from the mean and SD, within the range.
    """
    z = rng.standard_normal(n) + (0 if shift is None else shift)
    mean, sd, low, high = summary
    if n <= 3:  # too few people to carry the reported extremes and moments exactly
        return np.clip(mean + sd * z, low, high)
    out = np.empty(n)
    lo, hi = int(np.argmin(z)), int(np.argmax(z))
    middle = np.setdiff1d(np.arange(n), [lo, hi])
    out[lo], out[hi] = low, high
    m = middle.size
    mid_mean = (n * mean - low - high) / m
    mid_ss = (n - 1) * sd**2 + n * mean**2 - low**2 - high**2
    mid_sd = np.sqrt(max(mid_ss / m - mid_mean**2, 0.0))
    zm = z[middle]
    out[middle] = mid_mean + mid_sd * (zm - zm.mean()) / zm.std()
    return np.clip(out, low, high)


def _scaled(count: int, of: int, n: int) -> int:
    """A count of the thesis's cohort, scaled to a cohort of n."""
    return int(round(count * n / of))


def simulate_participants(
    experiment: str, groups: list[str], rng: np.random.Generator
) -> pd.DataFrame:
    """Participants drawn to Section 4.4's shares, means, SDs and ranges (exact counts at
    the thesis's cohort size, proportional ones at other sizes)."""
    d = DEMOGRAPHICS[experiment]
    if experiment == "individual":
        n = len(groups)
        roles = [(g, "p1") for g in groups]
        male, left = _scaled(d.male, d.n, n), _scaled(d.left_handed, d.n, n)
        gender = rng.permutation(["male"] * male + ["female"] * (n - male))
        hand = rng.permutation(["left"] * left + ["right"] * (n - left))
    else:
        n = 2 * len(groups)
        roles = [(g, a) for g in groups for a in AGENTS]
        total = sum(DYAD_GENDER_MIX.values())
        mm, ff = (_scaled(DYAD_GENDER_MIX[k], total, len(groups)) for k in ("MM", "FF"))
        mixes = rng.permutation(["MM"] * mm + ["FF"] * ff + ["MF"] * (len(groups) - mm - ff))
        gender = [{"M": "male", "F": "female"}[c] for m in mixes for c in rng.permutation(list(m))]
        mixed = min(_scaled(d.left_handed, d.n // 2, len(groups)), len(groups))
        pair_hands = rng.permutation(["mixed"] * mixed + ["right"] * (len(groups) - mixed))
        hand = [
            h
            for p in pair_hands
            for h in (rng.permutation(["left", "right"]) if p == "mixed" else ["right", "right"])
        ]
        right = [i for i, h in enumerate(hand) if h == "right"]
        for i in rng.choice(right, min(_scaled(d.dual_handed, d.n, n), len(right)), replace=False):
            hand[i] = "dual"
    male = np.array([g == "male" for g in gender], dtype=float)
    return pd.DataFrame(
        {
            "id": [f"{g}-{a}" for g, a in roles],
            "group": [g for g, _ in roles],
            "role": [a for _, a in roles],
            "handedness": list(hand),
            "gender": list(gender),
            "age": np.round(_standardised(rng, n, d.age)).astype(int),
            "height_cm": np.round(_standardised(rng, n, d.height, shift=1.2 * male)).astype(int),
        }
    )


def _samples(hand: Hand, t: np.ndarray, rng: np.random.Generator, s: MotionSettings) -> np.ndarray:
    xyz = hand.positions(t) + rng.normal(0.0, s.marker_noise_m, (t.size, 3))
    n_drops = rng.poisson(s.dropouts_per_minute * t[-1] / 60.0)
    for start in rng.integers(0, t.size, n_drops):
        length = min(int(rng.geometric(1 / s.dropout_mean_samples)), 30)
        xyz[start : start + length] = np.nan
    return xyz


def simulate_group(
    experiment: str,
    condition: str,
    group: str,
    participants: pd.DataFrame,
    seed: np.random.SeedSequence,
    s: MotionSettings,
    decider: FieldDeciderSettings | None = None,
) -> tuple[list[pd.DataFrame], list[dict], list[dict], list[dict]]:
    """All eight characters of one participant or dyad: samples, blocks, picks, trial info.
    With a decider (individuals only) the person decides with its field, not by the rule."""
    if decider is not None and experiment != "individual":
        raise ValueError("a field decider drives individuals only")
    seed, field_seed = seed.spawn(2) if decider is not None else (seed, None)
    rng = np.random.default_rng(seed)
    person = None if decider is None else FieldDecider(decider, np.random.default_rng(field_seed))
    members = participants[participants["group"] == group]
    style = "alone"
    if experiment == "dyadic":
        style = "parallel" if rng.random() < s.parallel_share[condition] else "serial"
    mean_adherence = s.adherence.get(condition, 1.0)
    if mean_adherence < 1.0:  # a condition with a distance rule
        mean_adherence = float(
            np.clip(mean_adherence + s.style_adherence.get(style, 0.0), 0, 0.999)
        )
    adherence = dict(
        zip(
            members["role"],
            _beta(mean_adherence, s.adherence_concentration, len(members), rng),
            strict=True,
        )
    )
    speed = dict(
        zip(members["role"], np.exp(rng.normal(0.0, s.speed_sd, len(members))), strict=True)
    )
    handed = dict(zip(members["role"], members["handedness"], strict=True))
    samples, blocks, picks, trials = [], [], [], []
    for index, character in enumerate(MOTION_CHARACTERS):
        scene = Scene(initial_layout(index, rng.permutation(len(BLOCK_IDS))), list(BLOCK_IDS))
        hands = {a: Hand(rest_xy(a, handed[a]), speed[a], rng, s) for a in members["role"]}
        trial = _Trial(condition, character, scene, hands, adherence, rng, s, person)
        conflicts = {
            "alone": trial.run_alone,
            "serial": trial.run_serial,
            "parallel": trial.run_parallel,
        }[style]()
        end = max(m[0] + m[1] for h in hands.values() for m in h.moves) + 0.5
        t = np.arange(int(np.ceil(end * s.rate_hz))) / s.rate_hz
        for agent, hand in hands.items():
            xyz = _samples(hand, t, rng, s)
            samples.append(
                pd.DataFrame(
                    {
                        "experiment": experiment,
                        "condition": condition,
                        "group": group,
                        "trial": character,
                        "agent": agent,
                        "t": t,
                        "wrist_x": xyz[:, 0],
                        "wrist_y": xyz[:, 1],
                        "wrist_z": xyz[:, 2],
                    }
                )
            )
        blocks += [
            {
                "group": group,
                "trial": character,
                "block_id": b,
                "colour": COLOUR_OF_BLOCK[b],
                "x": float(scene.xy[b - 1, 0]),
                "y": float(scene.xy[b - 1, 1]),
            }
            for b in BLOCK_IDS
        ]
        picks += [
            {"group": group, "trial": character, **p}
            for p in sorted(trial.picks, key=lambda p: p["t_grasp"])
        ]
        trials.append({"group": group, "trial": character, "style": style, "conflicts": conflicts})
    return samples, blocks, picks, trials


def simulate_motion(
    experiment: str,
    seed: int,
    s: MotionSettings,
    conditions: tuple[str, ...] = CONDITIONS,
    decider: FieldDeciderSettings | None = None,
) -> dict[str, pd.DataFrame]:
    """The four log tables of one experiment (plus the simulator's truth per trial), of
    the given conditions; with a decider, its people decide with a DNF of known parameters."""
    per_condition = (
        s.individuals_per_condition if experiment == "individual" else s.dyads_per_condition
    )
    prefix = "I" if experiment == "individual" else "D"
    groups = [f"{prefix}{i + 1:02d}" for i in range(per_condition * len(conditions))]
    root = seeds.sequence(seed, "motion_cohort", EXPERIMENTS_INDEX[experiment])
    participant_seed, *group_seeds = root.spawn(1 + len(groups))
    participants = simulate_participants(
        experiment, groups, np.random.default_rng(participant_seed)
    )
    condition_of = dict(zip(groups, np.repeat(conditions, per_condition), strict=True))
    samples, blocks, picks, trials = [], [], [], []
    for group, group_seed in zip(groups, group_seeds, strict=True):
        out = simulate_group(
            experiment, condition_of[group], group, participants, group_seed, s, decider
        )
        samples += out[0]
        blocks += out[1]
        picks += out[2]
        trials += out[3]
    return {
        "samples": pd.concat(samples, ignore_index=True),
        "blocks": pd.DataFrame(blocks),
        "picks": pd.DataFrame(picks)[
            ["group", "trial", "agent", "block_id", "t_grasp", "t_place", "segment"]
        ],
        "participants": participants,
        "truth": pd.DataFrame(trials),
    }
