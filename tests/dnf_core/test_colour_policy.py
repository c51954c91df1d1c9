"""The Colour policy field on hand-made scenes: the demonstrated order, a pair left."""

import itertools

import numpy as np
import pytest

from dnf_core.colour_policy import ColourFieldSettings, demonstrate, select_colours
from dnf_core.readout import NO_DECISION

SETTINGS = ColourFieldSettings()


def test_the_trace_is_lower_the_earlier_a_colour_was_shown():
    trace = demonstrate([2, 0, 3, 1], 4)
    at = trace[SETTINGS.sites(4)[:, 0].astype(int)]
    assert at[2] < at[0] < at[3] < at[1]  # shown 1st, 2nd, 3rd, 4th


def test_the_earliest_colour_left_wins_and_holds_while_a_block_of_it_remains():
    trace = demonstrate([0, 1, 2, 3], 4)
    present = np.ones((1, 30, 4), bool)
    present[0, 10:, 0] = False  # the last block of colour 0 goes at sample 10
    selected = select_colours(trace, present)[0]
    assert (selected[:10] == 0).all()
    assert (selected[12:] == 1).all()
    assert set(selected[10:12]) <= {1, NO_DECISION}


def test_a_pair_left_keeps_its_colour_until_both_blocks_are_gone():
    # "present" is per colour: a colour with one of its pair left is still present
    trace = demonstrate([0, 1, 2, 3], 4)
    present = np.zeros((1, 20, 4), bool)
    present[0, :, 3] = True
    present[0, :12, 2] = True  # colour 2's pair: the second block goes at sample 12
    selected = select_colours(trace, present)[0]
    assert (selected[:12] == 2).all() and (selected[14:] == 3).all()


def test_another_demonstrated_order_gives_another_choice():
    present = np.ones((1, 5, 4), bool)
    assert select_colours(demonstrate([0, 1, 2, 3], 4), present)[0, -1] == 0
    assert select_colours(demonstrate([3, 1, 0, 2], 4), present)[0, -1] == 3


def test_nothing_on_the_table_means_no_choice():
    trace = demonstrate([0, 1, 2, 3], 4)
    assert (select_colours(trace, np.zeros((2, 4, 4), bool)) == NO_DECISION).all()


@pytest.mark.parametrize("n_colours", [2, 3, 4, 5])
def test_every_order_of_2_to_5_colours_picks_the_earliest_colour_left(n_colours):
    """For every demonstrated order and every set of colours left on the table (held for
    three samples), the field selects the colour demonstrated earliest among them."""
    subsets = np.array(
        [m for m in itertools.product([False, True], repeat=n_colours) if any(m)], dtype=bool
    )
    present = np.repeat(subsets[:, None, :], 3, axis=1)
    for order in itertools.permutations(range(n_colours)):
        selected = select_colours(demonstrate(list(order), n_colours), present)[:, -1]
        rank = np.argsort(order)  # rank[c]: when colour c was shown
        expected = [min(np.flatnonzero(m), key=lambda c: rank[c]) for m in subsets]
        np.testing.assert_array_equal(selected, expected, err_msg=f"order {order}")
