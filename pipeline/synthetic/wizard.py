"""The "Wizard of Oz" decision-maker of Experiment 2 (Section 5.3).

A person who sees the table (the overhead camera) and commands the robot at the same
moments the model does: at the ready position, then within a second at the ready-to-grasp
pose (confirm, change, or wait; a wait is decided again each second). The wizard follows
the colour order (in the car task, the assembly order), avoids the block the participant
is reaching for as soon as it has seen the reach (after its reaction delay), leaves the
participant the block nearest their hand when the colour has more than one, and otherwise
takes the block of the current colour nearest the robot's gripper. Its two parameters are
assumptions in the config (closed_loop.wizard): the reaction delay, and the share of
decisions that miss the participant's reach.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dnf_core.policies import NO_BLOCK


@dataclass(frozen=True)
class WizardSettings:
    delay_s: float = 0.5  # from the participant's movement to the wizard seeing it
    lapse: float = 0.05  # share of decisions that miss the participant's reach


def wizard_decision(world, t: float, settings: WizardSettings, rng: np.random.Generator) -> int:
    """The block the wizard commands at time t (or NO_BLOCK: wait). `world` is the
    session's state: blocks on the table, the participant's reach, the robot's gripper."""
    remaining = list(world.scene.remaining)
    if not remaining:
        return NO_BLOCK
    seen = (
        world.human_target
        if world.human == "reach"
        and world.human_since <= t - settings.delay_s
        and rng.random() >= settings.lapse
        else None
    )
    options = [b for b in world.task.current(remaining, remaining) if b != seen]
    if len(options) > 1 and seen is None:  # leave the participant the block nearest them
        hand = world.hand.xy(t - settings.delay_s)
        options.remove(
            min(options, key=lambda b: float(np.hypot(*(world.scene.position(b) - hand))))
        )
    if not options:
        return NO_BLOCK
    if world.robot_target in options:  # confirm the block the robot is above
        return int(world.robot_target)
    gripper = world.arm.xy(t)
    return int(min(options, key=lambda b: float(np.hypot(*(world.scene.position(b) - gripper)))))
