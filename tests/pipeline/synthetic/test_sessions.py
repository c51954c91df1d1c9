"""Closed-loop sessions: when decisions count, what a conflict is, the wizard's delay, that
a session log is a valid HRC input, and the car task's rules (Chapter 6)."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from pipeline.ingest.hrc import HRC_CHARACTERS_SCHEMA, read_validated
from pipeline.measures.hrc import objective_measures
from pipeline.synthetic.session_tasks import BLOCKS, CAR_TASK, N_KINDS, TASKS, take_slot
from pipeline.synthetic.sessions import (
    Participant,
    Plan,
    SessionSettings,
    plans,
    simulate_in_shards,
    simulate_sessions,
)
from pipeline.synthetic.wizard import WizardSettings, wizard_decision
from pipeline.task_geometry import initial_layout

# A selective integrator and a layer (its fields the policy's) that inhibits where the
# partner's field peaks.
POLICY = dict(tau=3, h=-4, c_e=15, s_e=2, c_i=5, s_i=6, beta=4, c_gi=-0.05, s_w=6)
LAYER = dict(tau=3, h=-4, beta=4, s_w=6, c_e=0, s_e=1, c_i=30, s_i=1.5, c_gi=0.0)


ORDERS = pd.read_csv(Path(__file__).parents[3] / "data/reported/table_6_1_orders.csv")


def participant(condition="negotiation", experiment="exp1", trial="H") -> Participant:
    layout = initial_layout(0, np.arange(7))
    plan = Plan(
        experiment, "p", (condition, "wizard"), [[trial], [trial]], [[layout], [layout]], "right"
    )
    person = Participant(plan, SessionSettings(participants=2), np.random.default_rng(0))
    person.start(0.0)
    return person


def test_once_a_grasp_has_started_a_new_decision_does_not_change_it():
    person = participant()
    w = person.world
    w.robot, w.robot_target, w.grasping, w.robot_at = "grasp", 2, 2, 1.5
    person.robot_step(1.5, decision=5)  # the model now prefers block 5: too late
    assert 2 not in w.scene.remaining and 5 in w.scene.remaining
    assert w.blocks_robot == 1 and w.robot == "carry"


def test_at_the_ready_to_grasp_pose_the_robot_may_still_change_its_mind():
    person = participant()
    w = person.world
    person.robot_step(0.0, decision=3)
    assert w.robot == "approach" and w.robot_target == 3
    person.robot_step(w.robot_at, decision=4)  # at the pose: a new decision counts
    assert w.robot == "approach" and w.robot_target == 4 and w.conflicts == 0


def test_going_for_the_block_the_person_is_reaching_for_is_one_conflict():
    person = participant()
    w = person.world
    w.human, w.human_target, w.human_since, w.human_at = "reach", 3, 0.0, 9.0
    person.robot_step(0.0, decision=3)
    person.robot_step(w.robot_at, decision=3)  # at the pose, and the person still reaching
    assert w.conflicts == 1 and w.robot == "grasp"
    person.human_step(w.robot_at + 0.1)  # the person arrives during the robot's grasp: yields
    assert w.conflicts == 1  # the same attempt counts once
    assert w.human == "decide"
    assert person.wait_for_robot > SessionSettings().human.wait_for_robot  # adapts


def test_a_block_the_person_has_just_taken_is_a_conflict_for_the_robot_coming_for_it():
    person = participant()
    w = person.world
    person.robot_step(0.0, decision=1)
    w.scene.remaining.remove(1)  # the person took it meanwhile
    person.robot_step(w.robot_at, decision=2)
    assert w.conflicts == 1 and w.robot_target == 2


def test_the_wizard_avoids_the_persons_block_only_after_seeing_the_reach():
    person = participant("wizard")
    w = person.world
    w.human, w.human_target, w.human_since = "reach", 1, 10.0
    rng = np.random.default_rng(0)
    w.robot, w.robot_target = "pregrasp", 1
    settings = WizardSettings(delay_s=0.5, lapse=0.0)
    assert wizard_decision(w, 10.2, settings, rng) == 1  # not seen yet: confirms
    assert wizard_decision(w, 10.6, settings, rng) not in (1,)  # seen: changes or waits


def test_plans_counterbalance_the_condition_order():
    people = plans(SessionSettings(participants=8), seed=3)
    for experiment in ("exp1", "exp2"):
        firsts = [p.conditions[0] for p in people if p.experiment == experiment]
        assert len(set(firsts)) == 2 and firsts.count(firsts[0]) == 4


@pytest.fixture(scope="module")
def sessions():
    return simulate_sessions(SessionSettings(participants=2), POLICY, LAYER, seed=1)


def test_a_session_log_is_a_valid_hrc_input(sessions, tmp_path):
    characters, samples, frames = sessions
    path = tmp_path / "hrc_characters.csv"
    characters.to_csv(path, index=False)
    valid = read_validated(path, HRC_CHARACTERS_SCHEMA)
    assert len(valid) == 2 * 2 * 2 * 8  # experiments x participants x sessions x characters
    measures = objective_measures(valid)
    assert set(measures["measure"]) == {"completion_time", "robot_task_share", "conflicts"}
    assert (valid["blocks_robot"] <= valid["blocks_total"]).all()
    assert {"hand_x", "robot_x", "model_with_layer"} <= set(samples.columns)
    assert len(frames["t"]) > 10 and frames["condition"] == "negotiation"


def test_the_same_seed_gives_the_same_sessions(sessions):
    again, _, _ = simulate_sessions(SessionSettings(participants=2), POLICY, LAYER, seed=1)
    pd.testing.assert_frame_equal(again, sessions[0])


def test_the_car_parts_come_in_the_assembly_order_the_wheels_in_any():
    everything = list(range(1, 8))
    kinds = dict(CAR_TASK.kind_of_item)
    assert [kinds[b] for b in CAR_TASK.current(everything, everything)] == ["chassis"]
    assert [kinds[b] for b in CAR_TASK.current(everything[1:], everything[1:])] == ["cabin"]
    wheels = CAR_TASK.current(everything[2:], everything[2:])
    assert len(wheels) == 4 and {kinds[b] for b in wheels} == {"wheel"}
    assert [kinds[b] for b in CAR_TASK.current([7], [7])] == ["spoiler"]
    # the person avoiding the robot's wheel still has the other wheels, not the spoiler
    assert 7 not in CAR_TASK.current(everything[2:], everything[3:])


def test_a_part_goes_to_a_mount_of_its_kind_a_block_to_the_next_segment():
    slots = CAR_TASK.slots("car")
    assert [s.kind for s in slots].count("wheel") == 4 and len(slots) == 7
    wheel = take_slot(slots, "wheel")
    assert wheel.kind == "wheel" and len(slots) == 6 and slots[0].kind == "chassis"
    segments = BLOCKS.slots("H")
    first = segments[0].xy
    assert np.array_equal(take_slot(segments, "green").xy, first)  # colour does not matter


def test_every_task_has_the_colour_policys_number_of_kinds():
    for task in TASKS.values():
        assert len(task.kind_order) == N_KINDS
        assert len(task.kind_index) == 7
        assert set(task.kind_index) == set(range(N_KINDS))


def test_the_wizard_follows_the_assembly_order():
    person = participant("wizard", experiment="car", trial="car")
    w = person.world
    settings = WizardSettings(delay_s=0.5, lapse=0.0)
    assert wizard_decision(w, 0.0, settings, np.random.default_rng(0)) == 1  # the chassis
    w.scene.remaining.remove(1)
    assert wizard_decision(w, 0.0, settings, np.random.default_rng(0)) == 2  # the cabin


@pytest.fixture(scope="module")
def with_car_run():
    return simulate_sessions(
        SessionSettings(participants=2), POLICY, LAYER, seed=1, car_orders=ORDERS
    )


@pytest.fixture(scope="module")
def with_car(with_car_run):
    return with_car_run[0]


def test_the_car_trials_follow_table_6_1_and_fill_the_car(with_car, tmp_path):
    car = with_car[with_car["experiment"] == "car"]
    assert sorted(car["participant"].unique()) == [f"C{k:02d}" for k in range(1, 17)]
    third = car[car["participant"] == "C03"].sort_values("session_order")
    table = ORDERS[ORDERS["participant"] == 3].sort_values("trial")
    assert third["condition"].tolist() == table["condition"].tolist()
    assert third["session_order"].tolist() == [1, 2, 3, 4, 5, 6]
    assert (car["character"] == "car").all() and (car["blocks_total"] == 7).all()
    assert (car["time_s"] < SessionSettings().max_character_s).all()  # every car is built
    path = tmp_path / "hrc_characters.csv"
    with_car.to_csv(path, index=False)
    assert len(read_validated(path, HRC_CHARACTERS_SCHEMA)) == len(with_car)


def test_adding_the_car_task_leaves_the_chapter_5_sessions_as_they_were(sessions, with_car):
    chapter5 = with_car[with_car["experiment"] != "car"].reset_index(drop=True)
    pd.testing.assert_frame_equal(chapter5, sessions[0])


def test_the_kept_wrist_position_is_the_hands_own_at_every_step():
    person = participant()
    hand = person.world.hand
    hand.move_to(0.5, np.array([-0.25, 0.0]), 0.03)
    hand.move_to(1.0, np.array([0.1, 0.05]), 0.03, lift=0.05)  # superposed on the first
    for t in np.arange(0.0, 6.0, 0.15):
        assert np.array_equal(person.hand_xy(t), hand.xy(t))  # the same bits
        if t > 4.0 and len(hand.moves) == 2:
            hand.move_to(t + 0.3, np.array([0.0, -0.2]), 0.03)  # a new move after a still spell
    assert person._still is not None and person._still[1] == 3  # kept, and renewed


def test_sessions_in_shards_are_the_same_bytes_on_any_number_of_processes(with_car):
    settings = SessionSettings(participants=2)
    one = simulate_in_shards(settings, POLICY, LAYER, seed=1, car_orders=ORDERS, workers=1)
    two = simulate_in_shards(settings, POLICY, LAYER, seed=1, car_orders=ORDERS, workers=2)
    pd.testing.assert_frame_equal(one[0], two[0])
    pd.testing.assert_frame_equal(one[1], two[1])
    assert one[2]["participant"] == two[2]["participant"] and len(one[2]["t"]) > 10
    assert np.array_equal(np.stack(one[2]["hand"]), np.stack(two[2]["hand"]))
    # and a participant's sessions do not depend on the others batched with it
    pd.testing.assert_frame_equal(one[0], with_car)
