"""Closed-loop HRC sessions (Chapters 5-6): the fitted architecture acts as the robot.

A simulated person and a robot build the characters H 2 5 3 E 6 9 8 from seven blocks in
the colour order (Section 5.4), in two sessions per participant with counterbalanced
condition order (Section 5.1): Experiment 1 the model with the negotiation layer against
the model without it, Experiment 2 the model with it against a human "Wizard of Oz". In
Chapter 6's car task the same two assemble a toy car from seven parts in the assembly order
(`pipeline.synthetic.session_tasks`), six trials per participant in Table 6.1's orders of
the model (with the layer) and the wizard, with the same fitted models and no retraining.

- The robot: a planar arm (`pipeline.synthetic.robot`) whose decisions reach its
  controller only at the ready position and at the ready-to-grasp pose; once a grasp has
  started it is finished (Section 5.2). The model's decision comes from the fitted Chapter 4
  architecture (`dnf_core.online_architecture`: the colour shortlist, the integrator fed
  the robot's gripper as its own model and the person's wrist as the partner's, and the
  negotiation layer on top), fed the live scene at the fitting input's rate; without the
  layer, the integrator alone decides. The wizard (`pipeline.synthetic.wizard`) decides at
  the same moments as Section 5.3's protocol asks.
- The person: the Chapter 4 simulator's hand (minimum-jerk reaches, Fitts durations,
  decision latency), choosing by the colour order and distance with an adherence below
  100 %; it avoids a block the robot is grasping, notices the block the robot approaches
  only sometimes, and after each conflict is more likely to wait for the robot's action to
  end (the pilot's observation: people began to take turns). This carries over from the
  first session to the second.
- A conflict (Section 5.6): the robot goes for a block the person has just picked or is
  about to pick (reaching for it); one per robot attempt.

All participants run together, their fields on dnf_core's trial axis: one step of the
architecture advances every session. Objective measures come out of the simulation: they
are data, not calibration.
"""

from __future__ import annotations

from collections.abc import Mapping
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from multiprocessing import get_context

import numpy as np
import pandas as pd
from threadpoolctl import threadpool_limits

from dnf_core.colour_policy import demonstrate
from dnf_core.online_architecture import OnlineArchitecture
from dnf_core.policies import NO_BLOCK
from pipeline import seeds
from pipeline.constants import HRC_CHARACTERS, HRC_CONDITIONS
from pipeline.synthetic.motion import Hand, MotionSettings, Scene, choose_block
from pipeline.synthetic.robot import Arm, RobotSettings
from pipeline.synthetic.session_tasks import CAR, N_KINDS, TASKS, SessionTask, Slot, take_slot
from pipeline.synthetic.wizard import WizardSettings, wizard_decision
from pipeline.task_geometry import (
    BLOCK_HEIGHT_M,
    BLOCK_IDS,
    Grid,
    initial_layout,
    rest_xy,
)

EXPERIMENTS = ("exp1", "exp2")
RIGHT_HANDED = {"exp1": (38, 40), "exp2": (37, 40), "car": (14, 16)}  # Sections 5.5, 6.4
# Whether a model condition's robot decides with the negotiation layer (the car task's model
# is the whole architecture).
WITH_LAYER = {"negotiation": True, "no_negotiation": False, "model": True}


@dataclass(frozen=True)
class HumanSettings:
    """The person beside the robot (assumptions, in the config's closed_loop.human)."""

    adherence: float = 0.9  # chance of the nearest block of the current colour
    wait_for_robot: float = 0.2  # chance of waiting while the robot goes for a block
    adapt_step: float = 0.15  # added to that chance after each conflict
    notice_robot: float = 0.5  # chance of seeing which block the approaching robot goes for
    reset_s: float = 5.0  # the experimenter resets the blocks (not in the completion time)
    think_s: float = 0.0  # mean pause before each decision (gamma, shape 4): calibrated


@dataclass(frozen=True)
class SessionSettings:
    participants: int = 40
    step_s: float = 0.15  # the architecture's sample period: the fitting input's rate
    grid_cell_m: float = 0.03
    substeps: int = 1  # field steps per step, as the fits' (config chapter4.substeps)
    max_character_s: float = 400.0
    human: HumanSettings = HumanSettings()
    robot: RobotSettings = RobotSettings()
    wizard: WizardSettings = WizardSettings()
    motion: MotionSettings = MotionSettings()


def session_settings(
    section: Mapping, grid_cell_m: float, substeps: int = 1, think_s: float | None = None
) -> SessionSettings:
    """SessionSettings from the config's closed_loop section, the fits' grid and field steps
    per sample, and the person's calibrated think time (None: the config's, else 0)."""
    robot = dict(section["robot"])
    robot["ready_xy"] = tuple(robot["ready_xy"])
    human = {k: v for k, v in section["human"].items()}
    if think_s is not None:
        human["think_s"] = think_s
    return SessionSettings(
        participants=section["participants"],
        grid_cell_m=grid_cell_m,
        substeps=substeps,
        human=HumanSettings(**human),
        robot=RobotSettings(**robot),
        wizard=WizardSettings(**section["wizard"]),
        motion=MotionSettings(),
    )


@dataclass
class Plan:
    """One participant: experiment, id, the sessions' conditions in order (two in Chapter
    5, the car task's six trials), and per session the characters (or the car) in their
    order with their block (or part) layouts."""

    experiment: str
    participant: str
    conditions: tuple[str, ...]
    characters: list[list[str]]
    layouts: list[list[np.ndarray]]
    handedness: str

    @property
    def task(self) -> SessionTask:
        return TASKS[self.experiment]


def _hands(experiment: str, n: int, rng: np.random.Generator) -> np.ndarray:
    right, of = RIGHT_HANDED[experiment]
    right = min(n, round(right * n / of))
    return rng.permutation(["right"] * right + ["left"] * (n - right))


def car_plans(seed: int, orders: pd.DataFrame) -> list[Plan]:
    """The car task (Section 6.3): Table 6.1's 16 participants in its trial orders, one trial
    a session, each trial's parts in a random line across or along the table. Their ids are
    the calibrated cohort's (C01-C16), whose questionnaires they answer."""
    rng = seeds.stream(seed, "car_session_plans")
    people = sorted(orders["participant"].unique())
    hands = _hands(CAR, len(people), rng)
    out = []
    for p, person in enumerate(people):
        trials = orders[orders["participant"] == person].sort_values("trial")
        conditions = tuple(trials["condition"])
        layouts = [
            [initial_layout(int(rng.integers(2)), rng.permutation(len(BLOCK_IDS)))]
            for _ in conditions
        ]
        out.append(
            Plan(CAR, f"C{person:02d}", conditions, [[CAR]] * len(conditions), layouts, hands[p])
        )
    return out


def plans(
    settings: SessionSettings, seed: int, car_orders: pd.DataFrame | None = None
) -> list[Plan]:
    """Counterbalanced condition orders, random character orders and block layouts; the car
    task's plans after them when its trial orders are given."""
    out = []
    for e, experiment in enumerate(EXPERIMENTS):
        rng = seeds.stream(seed, "session_plans", e)
        n = settings.participants
        first = rng.permutation(np.arange(n) % 2)
        hands = _hands(experiment, n, rng)
        conditions = HRC_CONDITIONS[experiment]
        for p in range(n):
            order = (conditions[first[p]], conditions[1 - first[p]])
            characters, layouts = [], []
            for _ in order:
                chars = [HRC_CHARACTERS[k] for k in rng.permutation(len(HRC_CHARACTERS))]
                orientation = int(rng.integers(2))
                characters.append(chars)
                layouts.append(
                    [
                        initial_layout(orientation + k, rng.permutation(len(BLOCK_IDS)))
                        for k in range(len(chars))
                    ]
                )
            out.append(
                Plan(experiment, f"{experiment}_p{p + 1:02d}", order, characters, layouts, hands[p])
            )
    return out + ([] if car_orders is None else car_plans(seed, car_orders))


@dataclass
class World:
    """One character (or car) being built: its task, blocks (or parts), the slots still to
    fill, the person's hand, the robot's arm."""

    condition: str
    character: str
    task: SessionTask
    scene: Scene
    slots: list[Slot]
    hand: Hand
    arm: Arm
    start: float
    blocks_robot: int = 0
    conflicts: int = 0
    end: float | None = None
    human: str = "decide"  # decide, reach, carry
    human_at: float = 0.0
    human_target: int | None = None
    human_since: float = 0.0  # when the current reach began
    robot: str = "ready"  # ready, approach, pregrasp, grasp, carry, return
    robot_at: float = 0.0
    robot_target: int | None = None
    grasping: int | None = None  # the block of a grasp in progress (committed)
    attempt_counted: bool = False


class Participant:
    """One participant's two sessions, a character at a time."""

    def __init__(self, plan: Plan, settings: SessionSettings, rng: np.random.Generator):
        self.plan, self.s, self.rng = plan, settings, rng
        self.session, self.index = 0, 0
        self.speed = float(np.exp(rng.normal(0.0, settings.motion.speed_sd)))
        self.adherence = float(
            rng.beta(40 * settings.human.adherence, 40 * (1 - settings.human.adherence))
        )
        self.wait_for_robot = settings.human.wait_for_robot
        self.records: list[dict] = []
        self.world: World | None = None
        self.done = False
        self._still: tuple[Hand, int, np.ndarray] | None = None  # see hand_xy

    def latency(self) -> float:
        """The time before a decision: the hand's decision latency and the person's think
        time (pipeline.synthetic.pace calibrates its mean to the thesis's session times)."""
        latency = float(self.rng.gamma(6.0, self.s.motion.latency_s / 6.0))
        think = self.s.human.think_s
        return latency + (float(self.rng.gamma(4.0, think / 4.0)) if think > 0 else 0.0)

    def hand_xy(self, t: float) -> np.ndarray:
        """The wrist at t (`Hand.xy`), kept while the wrist is still. Once every move has
        ended, each adds its whole displacement (its minimum-jerk phase is clipped at 1), so
        the position is the same bits at any later t until a new move is planned. Most of a
        session the person thinks; evaluating every move of the character at every step was
        a fifth of the sessions' profile (a few per cent of their wall time)."""
        hand = self.world.hand
        if self._still is not None and self._still[0] is hand and self._still[1] == len(hand.moves):
            return self._still[2]
        xy = hand.xy(t)
        if all(t0 + duration <= t for t0, duration, *_ in hand.moves):
            self._still = (hand, len(hand.moves), xy)
        return xy

    def start(self, t: float) -> World:
        character = self.plan.characters[self.session][self.index]
        xy = self.plan.layouts[self.session][self.index]
        hand = Hand(rest_xy("p1", self.plan.handedness), self.speed, self.rng, self.s.motion)
        self.world = World(
            self.plan.conditions[self.session],
            character,
            self.plan.task,
            Scene(xy, list(BLOCK_IDS)),
            self.plan.task.slots(character),
            hand,
            Arm(self.s.robot),
            start=t,
            human_at=t + self.latency(),
            robot_at=t,
        )
        return self.world

    def finish(self, t: float) -> bool:
        """Record the character; start the next one (True) or end the participant."""
        w = self.world
        self.records.append(
            {
                "experiment": self.plan.experiment,
                "participant": self.plan.participant,
                "condition": w.condition,
                "session_order": self.session + 1,
                "character_order": self.index + 1,
                "character": w.character,
                "blocks_total": len(w.task.slots(w.character)),
                "blocks_robot": w.blocks_robot,
                "time_s": round(w.end - w.start, 1),
                "conflicts": w.conflicts,
            }
        )
        self.index += 1
        if self.index == len(self.plan.characters[self.session]):
            self.session, self.index = self.session + 1, 0
        if self.session == len(self.plan.conditions):
            self.done = True
            return False
        return True

    # the person -------------------------------------------------------------------------
    def human_step(self, t: float) -> None:
        w = self.world
        if w.human == "decide":
            robot_going = w.robot in ("approach", "grasp")  # for a block: the robot's turn
            if robot_going and self.rng.random() < self.wait_for_robot:
                w.human_at = t + 0.5  # take turns: look again in a moment
                return
            avoid = {w.grasping} - {None}
            if (
                w.robot in ("approach", "pregrasp")
                and self.rng.random() < self.s.human.notice_robot
            ):
                avoid.add(w.robot_target)
            available = w.task.current(
                w.scene.remaining, [b for b in w.scene.remaining if b not in avoid]
            )  # the instructed order; then by distance, as in the Chapter 4 simulator
            block = choose_block(
                "distance", w.scene, available, w.hand.xy(t), self.adherence, self.rng
            )
            if block is None:
                w.human_at = t + 0.5
                return
            w.human, w.human_target, w.human_since = "reach", block, t
            w.human_at = w.hand.move_to(t, w.scene.position(block), BLOCK_HEIGHT_M)
        elif w.human == "reach":
            block = w.human_target
            if block not in w.scene.remaining or w.grasping == block:
                self.conflict()  # the robot got there first: the person yields
                w.human, w.human_target, w.human_at = "decide", None, t + self.latency()
                return
            w.scene.remaining.remove(block)
            slot = take_slot(w.slots, w.task.kind_of_item[block])
            place = w.hand.move_to(
                t + self.s.motion.grasp_dwell_s,
                slot.xy,
                BLOCK_HEIGHT_M,
                self.s.motion.lift_m,
            )
            w.human, w.human_target = "carry", None
            w.human_at = place + self.s.motion.release_dwell_s
            if not w.slots:
                w.end = place
        elif w.human == "carry":
            w.human, w.human_at = "decide", t + self.latency()

    def conflict(self) -> None:
        w = self.world
        if not w.attempt_counted:
            w.conflicts += 1
            w.attempt_counted = True
            self.wait_for_robot = min(1.0, self.wait_for_robot + self.s.human.adapt_step)

    # the robot ---------------------------------------------------------------------------
    def robot_step(self, t: float, decision: int) -> None:
        w, s = self.world, self.s.robot
        valid = decision if decision in w.scene.remaining else None
        if w.robot == "ready":
            if valid is None:
                w.robot_at = t + s.wait_s
                return
            w.robot, w.robot_target, w.attempt_counted = "approach", valid, False
            w.robot_at = w.arm.move_to(t, w.scene.position(valid))
        elif w.robot in ("approach", "pregrasp"):  # at the ready-to-grasp pose: decide again
            target = w.robot_target
            arriving = w.robot == "approach"  # (not a wait that has already given way)
            if target not in w.scene.remaining:
                if arriving:
                    self.conflict()  # the person has just picked the block the robot came for
            elif w.human == "reach" and w.human_target == target and valid == target:
                self.conflict()  # the person is about to pick it, and the robot goes on
            if valid is None:
                w.robot, w.robot_at = "pregrasp", t + s.wait_s
            elif valid != target:
                w.robot, w.robot_target, w.attempt_counted = "approach", valid, False
                w.robot_at = w.arm.move_to(t, w.scene.position(valid))
            else:
                w.robot, w.grasping = "grasp", target
                w.robot_at = w.arm.hold(t, s.grasp_s)
        elif w.robot == "grasp":
            block, w.grasping = w.grasping, None
            if block in w.scene.remaining:
                w.scene.remaining.remove(block)
                w.blocks_robot += 1
                slot = take_slot(w.slots, w.task.kind_of_item[block])
                w.robot, w.robot_target = "carry", None
                w.robot_at = w.arm.hold(w.arm.move_to(t, slot.xy), s.place_s)
                if not w.slots:
                    w.end = w.robot_at
            else:  # the person took it during the grasp (already counted at the pose)
                w.robot, w.robot_target = "return", None
                w.robot_at = w.arm.move_to(t, w.arm.home)
        elif w.robot == "carry":
            w.robot = "return"
            w.robot_at = w.arm.move_to(t, w.arm.home)
        elif w.robot == "return":
            w.robot = "ready"
            w.robot_at = t


def simulate_sessions(
    settings: SessionSettings,
    policy: Mapping[str, float],
    layer: Mapping[str, float],
    seed: int,
    record: str | None = None,
    only: list[str] | None = None,
    car_orders: pd.DataFrame | None = None,
) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """Every participant's sessions (and, given Table 6.1's trial orders, the car task's
    trials). Returns the hrc_characters rows, the samples (per step: positions, states and
    the model's decisions) and, for the participant named `record` (default: the first of
    Experiment 1 to start with the negotiation layer), the fields, hand, gripper and blocks
    of its first character at every step. `only` restricts the run to some participants
    (each keeps its own plan and random stream, so a participant's rows are the same in any
    run that has it: `simulate_in_shards`). The samples are in plan order, each
    participant's in time order."""
    every = plans(settings, seed, car_orders)
    people = [
        Participant(p, settings, seeds.stream(seed, "session_person", k))
        for k, p in enumerate(every)
        if only is None or p.participant in only
    ]
    if record is None:
        record = default_record(every)
    grid = Grid(settings.grid_cell_m)
    n = len(people)
    starts = [p.start(0.0) for p in people]
    arch = OnlineArchitecture(
        {k: np.array([v]) for k, v in policy.items()},
        {k: np.array([v]) for k, v in layer.items()},
        grid.shape,
        np.stack([grid.cells(w.scene.xy[:, 0], w.scene.xy[:, 1]) for w in starts]),
        np.stack([p.plan.task.kind_index for p in people]),
        demonstrate(list(range(N_KINDS)), N_KINDS),
        substeps=settings.substeps,
    )
    samples, frames = [], {"t": [], "fields": [], "blocks": [], "hand": [], "robot": []}
    frames["participant"] = record
    paused = np.zeros(n)  # when a participant's next character starts (after a reset)
    t = 0.0
    while not all(p.done for p in people):
        t = round(t + settings.step_s, 6)
        hands = np.stack([p.hand_xy(t) if not p.done else np.zeros(2) for p in people])
        arms = np.stack([p.world.arm.xy(t) if not p.done else np.zeros(2) for p in people])
        on_table = np.array(
            [
                [b in p.world.scene.remaining and t >= paused[k] for b in BLOCK_IDS]
                for k, p in enumerate(people)
            ]
        )
        with_layer, without = arch.step(
            grid.cells(arms[:, 0], arms[:, 1]), grid.cells(hands[:, 0], hands[:, 1]), on_table
        )
        peaks = arch.peaks()
        for k, p in enumerate(people):
            if p.done or t < paused[k]:
                continue
            w = p.world
            while min(w.human_at, w.robot_at) <= t and w.end is None:
                if w.human_at <= w.robot_at:
                    p.human_step(w.human_at)
                else:
                    moment = w.robot_at
                    decision = (
                        wizard_decision(w, moment, settings.wizard, p.rng)
                        if w.condition == "wizard"
                        else int((with_layer if WITH_LAYER[w.condition] else without)[k])
                    )
                    p.robot_step(moment, decision)
            samples.append(
                (
                    p.plan.experiment, p.plan.participant, w.condition, p.session + 1,
                    w.character, t - w.start, *hands[k], *arms[k], w.robot,
                    int(w.robot_target or NO_BLOCK), int(with_layer[k]), int(without[k]),
                    float(peaks["with_layer"][k]), float(peaks["without"][k]),
                )
            )  # fmt: skip
            if record == p.plan.participant and p.session == 0 and p.index == 0:
                frames |= {
                    "blocks_xy": w.scene.xy,
                    "character": w.character,
                    "condition": w.condition,
                }
                frames["t"].append(t - w.start)
                frames["fields"].append({f: v[k].copy() for f, v in arch.fields().items()})
                frames["blocks"].append(on_table[k].copy())
                frames["hand"].append(hands[k])
                frames["robot"].append((arms[k], w.robot_target))
            timed_out = t - w.start > settings.max_character_s
            if w.end is not None or timed_out:
                if timed_out:
                    w.end = t
                if p.finish(max(w.end, t)):
                    paused[k] = t + settings.human.reset_s
                    fresh = p.start(paused[k])
                    arch.new_scene(
                        np.array([k]), grid.cells(fresh.scene.xy[:, 0], fresh.scene.xy[:, 1])[None]
                    )
    characters = pd.DataFrame([r for p in people for r in p.records])
    columns = [
        "experiment", "participant", "condition", "session_order", "character", "t",
        "hand_x", "hand_y", "robot_x", "robot_y", "robot_state", "robot_target",
        "model_with_layer", "model_without_layer", "peak_with_layer", "peak_without_layer",
    ]  # fmt: skip
    order = {p.plan.participant: k for k, p in enumerate(people)}
    samples = pd.DataFrame(samples, columns=columns)
    samples = samples.iloc[np.argsort(samples["participant"].map(order), kind="stable")]
    return characters, samples.reset_index(drop=True), frames


def default_record(every: list[Plan]) -> str | None:
    """The participant whose first character is drawn: the first to start with the layer."""
    return next((p.participant for p in every if p.conditions[0] == "negotiation"), None)


def _shard(job: tuple) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """One batch, with one BLAS thread whatever the process was given: Snakemake sets a
    job's BLAS threads to its `threads`, and two processes each multi-threading the fields'
    small products on two cores ran ten times slower than one thread each."""
    settings, policy, layer, seed, only, car_orders, record = job
    with threadpool_limits(1):
        return simulate_sessions(settings, policy, layer, seed, record, only, car_orders)


def simulate_in_shards(
    settings: SessionSettings,
    policy: Mapping[str, float],
    layer: Mapping[str, float],
    seed: int,
    car_orders: pd.DataFrame | None = None,
    workers: int = 1,
) -> tuple[pd.DataFrame, pd.DataFrame, dict]:
    """Every participant's sessions, one batch (`simulate_sessions`) per experiment, the
    batches on `workers` processes; rows and samples in plan order. Each participant's
    sessions depend only on its plan and random stream, but a field's float32 sums depend
    in their last bits on the rows batched with it, so the batches are fixed by the
    experiments and never by the workers: the outputs are the same bytes on any number
    of processes (tests/pipeline/synthetic/test_sessions.py)."""
    every = plans(settings, seed, car_orders)
    shares: dict[str, list[str]] = {}
    for plan in every:
        shares.setdefault(plan.experiment, []).append(plan.participant)
    record = default_record(every)
    jobs = [(settings, policy, layer, seed, share, car_orders, record) for share in shares.values()]
    if workers > 1 and len(jobs) > 1:
        with ProcessPoolExecutor(min(workers, len(jobs)), mp_context=get_context("spawn")) as pool:
            parts = list(pool.map(_shard, jobs))
    else:
        parts = [_shard(job) for job in jobs]
    characters = pd.concat([part[0] for part in parts], ignore_index=True)
    samples = pd.concat([part[1] for part in parts], ignore_index=True)
    drawn = [part[2] for part, share in zip(parts, shares.values(), strict=True) if record in share]
    return characters, samples, drawn[0] if drawn else parts[0][2]
