"""GRIM and GRIMMER by enumeration, against brute force and the GRIM paper's example."""

import itertools
import statistics

import pytest

from analysis.granularity import PrintedSummary, attainable_sums, check_mean_sd


def test_attainable_sums_and_squares_are_those_of_every_multiset():
    n, top = 4, 5
    brute = {}
    for values in itertools.combinations_with_replacement(range(top + 1), n):
        brute.setdefault(sum(values), set()).add(sum(v * v for v in values))
    found = attainable_sums(n, top, n * top)
    assert set(found) == set(brute)
    for total, squares in brute.items():
        assert {q for q in range(found[total].bit_length()) if found[total] >> q & 1} == squares


@pytest.mark.parametrize("granularity", [1, 3])
@pytest.mark.parametrize("ddof", [0, 1])
def test_a_summary_is_possible_exactly_when_some_data_round_to_it(granularity, ddof):
    n, tol = 5, 0.005
    summaries = set()
    for units in itertools.combinations_with_replacement(range(19), n):  # every value the
        # means and SDs below allow: one deviation is at most sqrt(n - ddof) SDs
        values = [u / granularity for u in units]
        sd = statistics.stdev(values) if ddof else statistics.pstdev(values)
        summaries.add((round(statistics.fmean(values), 2), round(sd, 2)))
    for mean in (0.4, 0.6, 1.2, 2.0, 3.07):
        for sd in (0.0, 0.49, 0.5, 0.55, 1.1, 1.87):
            got = check_mean_sd(PrintedSummary(mean, tol, sd, tol, n, granularity, ddof)).possible
            # brute force rounds half-even on binary floats; skip the knife-edge cases
            edge = any(
                abs(abs(v - mean) - tol) < 1e-9 or abs(abs(s - sd) - tol) < 1e-9
                for v, s in summaries
            )
            if not edge:
                assert got == ((mean, sd) in summaries), (mean, sd)


def test_the_grim_papers_example_is_impossible_with_its_nearest_means():
    # Brown & Heathers (2017): a mean of 5.19 from 28 integers cannot exist
    result = check_mean_sd(PrintedSummary(5.19, 0.005, 1.0, 0.005, 28))
    assert not result.possible_mean and not result.possible
    assert result.nearest_mean == pytest.approx(145 / 28)


def test_forty_counts_of_0_1_2_give_both_sd_conventions():
    # 25 zeros, 12 ones, 3 twos: mean 0.45, sample SD 0.6385, population SD 0.6305
    assert check_mean_sd(PrintedSummary(0.45, 0.005, 0.64, 0.005, 40, ddof=1)).possible
    assert not check_mean_sd(PrintedSummary(0.45, 0.005, 0.63, 0.005, 40, ddof=1)).possible
    assert check_mean_sd(PrintedSummary(0.45, 0.005, 0.63, 0.005, 40, ddof=0)).possible
