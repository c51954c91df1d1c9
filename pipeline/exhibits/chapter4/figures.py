"""Figures of Chapters 3-4: kernel shapes (Fig 3.4), activation snapshots over the table top
(Figs 4.3-4.5) and an animation of one trial's field, which the thesis could only describe.

Snapshots replay one recorded trial through the fitted model and show the own field's
activation over the table, the blocks still on it, the wrist (a dot), the upper torso (an
ellipse at the participant's side of the table) and the block the model predicts.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402
from matplotlib.patches import Ellipse, Rectangle  # noqa: E402

from dnf_core.elements import MixtureKernel  # noqa: E402
from dnf_core.negotiation import record_layer, replay_layer  # noqa: E402
from dnf_core.policies import Scenes, record_activation, replay  # noqa: E402
from pipeline.chapter4.moments import (  # noqa: E402
    conflict_moment,
    first_test_rows,
    individual_moments,
)
from pipeline.chapter4.result import FitResult  # noqa: E402
from pipeline.chapter4.run import FitJob  # noqa: E402
from pipeline.exhibits.figure_files import not_drawn, save_animation  # noqa: E402
from pipeline.task_geometry import BLOCK_IDS, BLOCK_SIZE_M, COLOUR_OF_BLOCK, TABLE_SIZE_M  # noqa: E402

# Fig 3.4's three regimes, in the parameters of Eq 4.2 (cells; the same values the dnf_core
# behaviour tests show selecting, holding a memory and detecting).
KERNEL_REGIMES = {
    "working memory": ({"c_e": 25, "s_e": 4, "c_i": 0, "s_i": 10, "c_gi": -0.2}, "green"),
    "detection": ({"c_e": 8, "s_e": 4, "c_i": 8, "s_i": 8, "c_gi": 0.0}, "blue"),
    "selection": ({"c_e": 20, "s_e": 4, "c_i": 0, "s_i": 10, "c_gi": -1.0}, "red"),
}
TORSO_M = (0.36, 0.16)  # assumed width and depth of the upper-torso ellipse
EXTENT = (-TABLE_SIZE_M[0] / 2, TABLE_SIZE_M[0] / 2, -TABLE_SIZE_M[1] / 2, TABLE_SIZE_M[1] / 2)


def kernel_shapes(size: int = 101) -> plt.Figure:
    """Fig 3.4: each kernel's response to a unit impulse at the centre of a 1D field."""
    fig, ax = plt.subplots(figsize=(6.5, 3.8))
    impulse = np.zeros((1, 1, size))
    impulse[..., size // 2] = 1.0
    x = np.arange(size) - size // 2
    for label, (params, colour) in KERNEL_REGIMES.items():
        kernel = MixtureKernel(
            name=label, shape=(size,), circular=False, normalized=False, **params
        )
        w = MixtureKernel.apply(kernel.init(1, 1, float), impulse)[0, 0]
        ax.plot(x, w, color=colour, lw=1.8, label=label)
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_xlabel("distance from the active cell (cells)")
    ax.set_ylabel("interaction w(x)")
    ax.legend(frameon=True)
    return fig


def _table(
    ax: plt.Axes, scenes: Scenes, blocks_xy, row: int, sample: int, activation, prediction: int
):
    """The activation image over the table, the blocks still on it (prediction outlined) and
    the outline of the supra-threshold region (gold): one peak, none, or several."""
    low, high = min(float(activation.min()), -1.0), max(float(activation.max()), 1.0)
    image = ax.imshow(
        activation,
        origin="lower",
        extent=EXTENT,
        cmap="RdBu_r",
        norm=TwoSlopeNorm(vmin=low, vcenter=0.0, vmax=high),  # white = the threshold u = 0
    )
    for k, block in enumerate(BLOCK_IDS):
        if not scenes.present[row, sample, k]:
            continue
        x, y = blocks_xy[row, k]
        chosen = block == prediction
        ax.add_patch(
            Rectangle(
                (x - BLOCK_SIZE_M / 2, y - BLOCK_SIZE_M / 2),
                BLOCK_SIZE_M,
                BLOCK_SIZE_M,
                fc=COLOUR_OF_BLOCK[block],
                ec="white" if chosen else "black",
                lw=2.0 if chosen else 0.6,
            )
        )
    if activation.max() > 0:  # the supra-threshold region, above the blocks
        ax.contour(activation, levels=[0.0], origin="lower", extent=EXTENT,
                   colors="gold", linewidths=1.6, zorder=5)  # fmt: skip
    return image


def _to_table(scenes: Scenes, cells: np.ndarray) -> np.ndarray:
    """Cell (row, col) -> table (x, y) metres."""
    rows, cols = scenes.shape
    x = ((cells[..., 1] + 0.5) / cols - 0.5) * TABLE_SIZE_M[0]
    y = ((cells[..., 0] + 0.5) / rows - 0.5) * TABLE_SIZE_M[1]
    return np.stack([x, y], axis=-1)


def _decorate(ax, wrist_xy, torso_xy, title):
    ax.plot(*wrist_xy, "o", ms=7, mfc="white", mec="black")
    ax.plot([torso_xy[0], wrist_xy[0]], [torso_xy[1], wrist_xy[1]], color="0.85", lw=1.5)
    ax.add_patch(Ellipse(torso_xy, *TORSO_M, fc="0.8", ec="black", lw=0.8))
    ax.set_xlim(EXTENT[0], EXTENT[1])
    ax.set_ylim(EXTENT[2] - 0.15, EXTENT[3] + 0.15)
    ax.set_aspect("equal")
    ax.set_title(title, fontsize=9)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")


def _torso(wrist_xy: np.ndarray, side: float) -> np.ndarray:
    return np.array([np.clip(wrist_xy[0], -0.3, 0.3) * 0.5, side * (TABLE_SIZE_M[1] / 2 + 0.08)])


def _label(block: int) -> str:
    return {0: "none", -1: "undecided"}.get(int(block), f"block {int(block)}")


def snapshots(
    record,
    scenes: Scenes,
    panels: list[tuple[int, int, float]],
    predictions: np.ndarray,
) -> plt.Figure:
    """One panel per (trial row, sample, torso side): the field after that sample, where
    record(samples) gives the field's activation after each sample (samples, T, *shape).

    The torso side is -1 for an agent sitting at y < 0 (p1), +1 for y > 0 (p2).
    """
    samples = sorted({sample for _, sample, _ in panels})
    frames = record(samples)
    blocks = _to_table(scenes, scenes.blocks)
    wrists = _to_table(scenes, scenes.wrist)
    fig, axes = plt.subplots(
        1, len(panels), figsize=(5.6 * len(panels), 4.8), squeeze=False, layout="constrained"
    )
    for ax, (row, sample, side) in zip(axes[0], panels, strict=True):
        predicted = int(predictions[row, sample])
        image = _table(
            ax, scenes, blocks, row, sample, frames[samples.index(sample), row], predicted
        )
        wrist = wrists[row, sample]
        _decorate(
            ax,
            wrist,
            _torso(wrist, side),
            f"sample {sample}: predicted {_label(predicted)}",
        )
    fig.colorbar(image, ax=axes[0].tolist(), shrink=0.8, label="activation u (0 = threshold)")
    return fig


def animate_trial(
    params, scenes: Scenes, trial: int, predictions: np.ndarray, path, substeps: int, fps: int = 6
):
    """A GIF of the field over one trial, one frame per sample (6.7 Hz after downsampling)."""
    n = int(scenes.valid[trial].sum())
    one = scenes.subset(np.array([trial]))
    frames = record_activation(params, one, list(range(n)), substeps)[:, 0]
    blocks = _to_table(scenes, scenes.blocks)
    wrists = _to_table(scenes, scenes.wrist)
    fig, ax = plt.subplots(figsize=(6.0, 4.8), layout="constrained")

    def draw(k):
        ax.clear()
        _table(ax, scenes, blocks, trial, k, frames[k], int(predictions[trial, k]))
        label = int(scenes.labels[trial, k]) or "none"
        _decorate(
            ax,
            wrists[trial, k],
            _torso(wrists[trial, k], -1.0),
            f"sample {k}: predicted {_label(predictions[trial, k])}, next {label}",
        )

    save_animation(fig, draw, range(n), path, fps)


def model_figures(
    individual: FitJob,
    distance: FitResult,
    dyadic: FitJob,
    negotiation: FitResult,
) -> dict[str, tuple[plt.Figure, str] | Callable[[Path], None]]:
    """Figs 4.3-4.5 from held-out trials by builder name, each with the words that say which
    trial and moment it shows (the registry caption goes before them), and the trial
    animation as a function that writes it to a path."""
    substeps = individual.settings.substeps
    params = distance.parameter_arrays()
    predictions = replay(params, individual.scenes, substeps)[0]
    rows = first_test_rows(individual.index.frame, individual.split)
    row, first, second = individual_moments(individual.scenes, rows)
    group, trial = individual.index.frame.iloc[row][["group", "trial"]]
    where = f"Participant {group}, character {trial} (a test participant)"
    out = {
        figure_id: (
            snapshots(
                lambda samples: record_activation(params, individual.scenes, samples, substeps),
                individual.scenes,
                [(row, sample, -1.0)],
                predictions,
            ),
            f"{where}, {text}.",
        )
        for figure_id, sample, text in (
            ("first_approach", first, "approaching the first block"),
            ("second_approach", second, "approaching the second block after placing the first"),
        )
    }
    out["conflict_moment"] = _figure_4_5(dyadic, negotiation)
    out["trial_animation"] = lambda path: animate_trial(
        params, individual.scenes, row, predictions, path, substeps
    )
    return out


def _figure_4_5(dyadic: FitJob, negotiation: FitResult) -> tuple[plt.Figure, str]:
    """Both partners' own fields under the layer at Fig 4.5's moment (`conflict_moment`): the
    row's agent on the left, the partner (the row's simulation of the partner, which is the
    partner's own field) on the right, each with the block the layer predicts for it."""
    substeps = dyadic.settings.substeps
    moment = conflict_moment(dyadic.scenes, dyadic.index.frame, dyadic.split)
    if moment is None:  # a small or real cohort may have none: the figure says so
        reason = "no test dyad approaches one block together, so Fig 4.5 has no moment"
        return not_drawn(reason), f"n/a: {reason}."
    row, sample, block, taker = moment
    one = dyadic.scenes.subset(np.array([row]))
    policy, layer = negotiation.policy_arrays(), negotiation.parameter_arrays()
    frames = record_layer(policy, layer, one, [sample], substeps)
    own, partner = (p[0, 0] for p in replay_layer(policy, layer, one, substeps))
    alone = (
        replay(policy, one, substeps)[0, 0],
        replay(policy, one.as_seen_by_partner(), substeps)[0, 0],
    )
    # the two fields as two rows of one batch: the agent's view and the partner's
    pair = Scenes(
        one.shape,
        np.repeat(one.blocks, 2, axis=0),
        np.repeat(one.present, 2, axis=0),
        np.concatenate([one.wrist, one.partner_wrist]),
        np.repeat(one.valid, 2, axis=0),
        np.concatenate([one.labels, one.partner_labels]),
    )
    stacked = np.stack([frames["own"][:, 0], frames["partner"][:, 0]], axis=1)
    agents = dyadic.index.frame.iloc[row]
    side = -1.0 if agents["agent"] == "p1" else 1.0
    fig = snapshots(
        lambda _samples: stacked, pair, [(0, sample, side), (1, sample, -side)],
        np.stack([own, partner]),
    )  # fmt: skip
    faster = agents["agent"] if taker == "own" else ("p2" if agents["agent"] == "p1" else "p1")
    detail = (
        f"Dyad {agents['group']}, character {agents['trial']} (a test dyad), sample {sample}: "
        f"both wrists head for block {block} and {faster} takes it (the first test dyad with "
        "such a moment, at the sample both are nearest it together). With the layer: "
        f"{agents['agent']} {_label(own[sample])}, the partner "
        f"{_label(partner[sample])}; without it: {_label(alone[0][sample])} and "
        f"{_label(alone[1][sample])}."
    )
    return fig, detail


CONFLICT_BARS = (
    ("without", "without the layer (individual models)", "0.55"),
    ("uncoupled", "the layer's fields, coupling off", "0.75"),
    ("with", "with the negotiation layer", "tab:blue"),
)


def conflicts_figure(layers, labels: dict[str, str]) -> plt.Figure:
    """Predicted conflicts per trial on the test dyads, per dyadic condition: without the
    layer, its fields with the coupling off, with it; beside them the conflicts of the logs.
    Bars: mean over the seeded replicates; whiskers: their range."""
    ids = [k for k in labels if k in layers]
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    width = 0.2
    x = np.arange(len(ids))
    for j, (source, name, colour) in enumerate(CONFLICT_BARS):
        values = np.array(
            [[f.conflicts[source]["test"]["per_trial"] for f in layers[k]] for k in ids]
        )
        mean = values.mean(axis=1)
        span = np.stack([mean - values.min(axis=1), values.max(axis=1) - mean])
        ax.bar(x + (j - 1.5) * width, mean, width, yerr=span, capsize=3, color=colour, label=name)
    logged = [layers[k][0].conflicts["with"]["test"]["logged_per_trial"] for k in ids]
    ax.bar(x + 1.5 * width, logged, width, color="black", label="in the logs (both wrists)")
    ax.set_xticks(x, [labels[k] for k in ids], fontsize=8)
    ax.set_ylabel("conflicts per trial (test dyads)")
    ax.legend(fontsize=7, frameon=False)
    return fig
