"""The posture-sweep figure of ``ergofatigue optimize`` (Figures 12–13 of Ma et al.): stress
(Eq. 11), discomfort (Eq. 12), objective (Eq. 10) and posture versus distance, and the Pareto
front, drawn from the result's rows (nothing is recomputed)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from ergofatigue.render.figure_base import (
    add_series,
    hollow_marker,
    line_style,
    name_panel,
    new_figure,
)

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from ergofatigue.results.posture import OptimizeResult


def optimize_figure(result: OptimizeResult) -> Figure:
    """The distance sweep of ``ergofatigue optimize`` (Figures 12–13 of Ma et al.).

    Six panels over the reachable distances: the stress index (Eq. 11), the discomfort of each
    solved joint (Eq. 12's terms, log scale: they span decades) and in total, the objective
    (Eq. 10) with the grid and refined optima, the Pareto front (normalised stress against
    normalised discomfort over the sweep, the front's points for w1 = 0 … 1 marked) and the
    solved joint angles. The values are the result's rows; nothing is recomputed.
    Unreachable distances are left out of the curves (their rows say why).
    """
    w1, w2 = result.weights
    figure, axes = new_figure(
        2,
        3,
        f"{result.name}: posture by distance to the target "
        f"(P{result.percentile:.3g}, w1 = {w1:g}, w2 = {w2:g})",
    )
    sweep = _Sweep(result, [r for r in result.rows if r.reachable])
    _stress_panel(axes[0, 0], sweep)
    _joint_discomfort_panel(axes[0, 1], sweep)
    _discomfort_panel(axes[0, 2], sweep)
    _objective_panel(axes[1, 0], sweep)
    _pareto_panel(axes[1, 1], sweep)
    _posture_panel(axes[1, 2], sweep)
    return figure


@dataclass(frozen=True)
class _Sweep:
    """An optimize result and its reachable rows, as the panels of :func:`optimize_figure` use them."""

    result: OptimizeResult
    rows: list

    @property
    def distance(self) -> list[float]:
        return [r.distance_m for r in self.rows]

    def panel(self, ax: Axes, name: str, y_label: str) -> Axes:
        name_panel(ax, f"{self.result.name}: {name}")
        ax.set_title(name)
        ax.set_xlabel("distance to the target [m]")
        ax.set_ylabel(y_label)
        ax.grid(True, alpha=0.3)
        return ax

    def optimum_marks(self, ax: Axes, value, suffix: str = "", legend: bool = True) -> None:
        best, refined = self.result.optimum, self.result.refined
        add_series(
            ax,
            [best.distance_m],
            [value(best)],
            f"grid optimum{suffix}",
            **hollow_marker("o", 8),
            label=f"grid optimum {best.distance_m:.3f} m" if legend else "_nolegend_",
        )
        if refined is not None:
            add_series(
                ax,
                [refined.distance_m],
                [value(refined)],
                f"refined optimum{suffix}",
                linestyle="none",
                marker="*",
                markersize=12,
                color="black",
                label=(f"refined optimum {refined.distance_m:.3f} m" if legend else "_nolegend_"),
            )


def _stress_panel(ax: Axes, sweep: _Sweep) -> None:
    ax = sweep.panel(ax, "stress index (Eq. 11)", "stress index S = Σ (Γ/Γmax)² [–]")
    _total_series(ax, sweep, "stress index", lambda r: r.stress_index, marker="o", label="S")


def _discomfort_panel(ax: Axes, sweep: _Sweep) -> None:
    ax = sweep.panel(ax, "discomfort, all joints", "discomfort D [–]")
    _total_series(ax, sweep, "discomfort", lambda r: r.discomfort, marker="s", label="D")


def _total_series(ax: Axes, sweep: _Sweep, series: str, value, marker: str, label: str) -> None:
    """One index over the sweep (``value`` of a row) with the optima marked on it."""
    add_series(
        ax,
        sweep.distance,
        [value(r) for r in sweep.rows],
        series,
        color="black",
        marker=marker,
        markersize=3,
        label=label,
    )
    sweep.optimum_marks(ax, value)
    ax.legend(fontsize="small")


def _joint_discomfort_panel(ax: Axes, sweep: _Sweep) -> None:
    ax = sweep.panel(ax, "discomfort per joint (Eq. 12)", "discomfort [–]")
    _joint_series(ax, sweep, "discomfort", lambda r: r.discomfort_by_joint)
    ax.set_yscale("log")
    ax.legend(fontsize="small")


def _joint_series(ax: Axes, sweep: _Sweep, series: str, values) -> None:
    """A curve per solved joint over the sweep, ``values`` of a row holding each joint's."""
    joints = sweep.result.solved_joints
    for n, joint in enumerate(joints):
        add_series(
            ax,
            sweep.distance,
            [(values(r) or {})[joint] for r in sweep.rows],
            f"{series} {joint}",
            label=joint.replace("_", " "),
            **{**line_style(n, len(joints)), "markersize": 3},
        )


def _objective_panel(ax: Axes, sweep: _Sweep) -> None:
    ax = sweep.panel(ax, "objective (Eq. 10)", "normalised value [–]")
    w1, w2 = sweep.result.weights
    rows, distance = sweep.rows, sweep.distance
    add_series(
        ax,
        distance,
        [r.objective for r in rows],
        "objective",
        color="black",
        linewidth=2.0,
        label=f"objective {w1:g}·S/Smax + {w2:g}·D/Dmax",
    )
    add_series(
        ax,
        distance,
        [r.stress_normalised for r in rows],
        "stress normalised",
        color="0.35",
        linestyle="--",
        label="S/Smax",
    )
    add_series(
        ax,
        distance,
        [r.discomfort_normalised for r in rows],
        "discomfort normalised",
        color="0.55",
        linestyle=":",
        linewidth=2.0,
        label="D/Dmax",
    )
    sweep.optimum_marks(ax, lambda r: r.objective)
    ax.legend(fontsize="small")


def _pareto_panel(ax: Axes, sweep: _Sweep) -> None:
    ax = sweep.panel(ax, "Pareto front", "normalised discomfort D/Dmax [–]")
    ax.set_xlabel("normalised stress S/Smax [–]")
    add_series(
        ax,
        [r.stress_normalised for r in sweep.rows],
        [r.discomfort_normalised for r in sweep.rows],
        "sweep",
        color="0.5",
        linestyle="-",
        marker=".",
        label="every distance",
    )
    front = sweep.result.pareto
    add_series(
        ax,
        [p.stress_normalised for p in front],
        [p.discomfort_normalised for p in front],
        "pareto front",
        **hollow_marker("D", 6),
        label="best for w1 = 0 … 1",
    )
    for point in (front[0], front[len(front) // 2], front[-1]):
        ax.annotate(
            f"w1 = {point.stress_weight:g}",
            (point.stress_normalised, point.discomfort_normalised),
            textcoords="offset points",
            xytext=(6, 6),
            fontsize="small",
        )
    ax.legend(fontsize="small")


def _posture_panel(ax: Axes, sweep: _Sweep) -> None:
    ax = sweep.panel(ax, "posture", "joint angle [deg]")
    _joint_series(ax, sweep, "angle", lambda r: r.posture_deg)
    for n, joint in enumerate(sweep.result.solved_joints):
        sweep.optimum_marks(
            ax, lambda r, joint=joint: (r.posture_deg or {})[joint], f" {joint}", n == 0
        )
    ax.legend(fontsize="small")
