"""The checks of a recording's time stamps and angles, and what is accepted instead of refused.

Time stamps
    Strictly increasing, always. Uniform: every step within 1 % of the median step
    (:data:`MAX_STEP_JITTER`). Stamps *rounded to their printed precision* (60 Hz written with
    3 decimals: steps of 0.016 and 0.017 s) are accepted when the true step is no multiple of
    the printed unit, every step is within one unit of the median, and every stamp within
    half a unit (10 % more for the fit) of the uniform grid that fits them best (least
    squares): that grid is then taken as the recording's times. Truly non-uniform recordings (gaps, variable
    rates) are refused unless resampling is asked for: then every column is linearly
    interpolated onto the median step from the first to the last stamp (interpolation invents
    no extrema, but bridges a gap with a straight line: the note says how many frames
    changed).
Angles
    Within each joint's range of motion (:data:`ergofatigue.body.joints.JOINT_LIMITS_DEG`).
    Angles up to a tolerance beyond it (inverse-kinematics noise, e.g. −0.054° of elbow flexion)
    are kept or clamped as asked and counted in a note; beyond the tolerance they are refused.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from ergofatigue.body.joints import JOINT_LIMITS_DEG
from ergofatigue.errors import Problem, TaskFileError

BeyondRange = Literal["keep", "clamp"]

#: Largest deviation of a time step from the recording's median step, as a fraction of it.
#: Beyond it the recording is not uniform (a dropped frame is a 100 % step).
MAX_STEP_JITTER = 0.01
#: Steps within this fraction of the median step are uniform as they are: the stamps differ
#: from a uniform grid only in the last digits of a double (0.01·i printed and read back).
EXACT_STEP = 1e-6
#: Most decimals looked for in printed time stamps (nanoseconds).
MAX_DECIMALS = 9
#: Time stamps lie within ±this [s] (about 31 years, the range of a load schedule's from_s):
#: beyond it a double cannot hold a millisecond step, and differences of stamps overflow.
MAX_TIME_S = 1e9
#: Smallest time step [s] (1 MHz): motion capture records at a few kHz at most; below it the
#: filter's derivatives (angle / step²) leave the range of meaningful torques.
MIN_STEP_S = 1e-6
#: Largest time step [s] (one frame an hour): a frame is a posture held until the next, and
#: a sparser series is no recording of motion.
MAX_STEP_S = 3600.0


def _problem(path, line, column, reason) -> TaskFileError:
    return TaskFileError([Problem(str(path), column, reason, line)])


def check_time(time_s: np.ndarray, path: str, first_line: int, column: str) -> float:
    """Refuse time stamps that do not increase, or whose steps are not uniform within 1 %;
    return the median step [s]."""
    median = _increasing(time_s, path, first_line, column)
    bad = _first_jitter(time_s, median, MAX_STEP_JITTER * median)
    if bad is not None:
        step = time_s[bad] - time_s[bad - 1]
        raise _problem(
            path,
            first_line + bad,
            column,
            f"time step of {step:.6g} s (from "
            f"{time_s[bad - 1]:.9g} s) differs from the median step {median:.6g} s by "
            f"more than {MAX_STEP_JITTER:.0%}: the recording has a gap or jitter; "
            "resample it to a uniform rate first (or set motion.resample)",
        )
    return median


def _increasing(time_s: np.ndarray, path: str, first_line: int, column: str) -> float:
    """The median step [s] of strictly increasing time stamps; refuse others."""
    if time_s.size < 2:
        raise _problem(
            path, first_line, "", f"the recording has {time_s.size} frame(s); it needs at least two"
        )
    if max(-time_s.min(), time_s.max()) > MAX_TIME_S:  # before differences that overflow
        i = int(np.argmax(np.abs(time_s) > MAX_TIME_S))
        raise _problem(
            path,
            first_line + i,
            column,
            f"time {float(time_s[i])} s is beyond ±{MAX_TIME_S:g} s (about 31 years); "
            "check the time column and its unit (seconds)",
        )
    step = np.diff(time_s)
    # Reductions first (no temporaries), the search for the first bad step only on failure.
    if step.min() <= 0:
        i = int(np.argmax(step <= 0)) + 1
        verb = "repeats" if step[i - 1] == 0 else "decreases"
        raise _problem(
            path,
            first_line + i,
            column,
            f"time {verb}: {time_s[i]:.9g} s after "
            f"{time_s[i - 1]:.9g} s; time stamps must increase",
        )
    median = float(np.median(step))
    # Within the jitter a step may have of its median, a bound's own rate is accepted
    # (stamps i·1e-6 differ by 1e-6 s only to rounding).
    if median < MIN_STEP_S * (1 - MAX_STEP_JITTER):
        why = "smaller steps make the accelerations (angle / step²) meaningless"
        raise _step_problem(path, first_line, column, median, f"below {MIN_STEP_S:g} s: {why}")
    if median > MAX_STEP_S * (1 + MAX_STEP_JITTER):
        why = "a frame is a posture held until the next; this is no recording of motion"
        raise _step_problem(path, first_line, column, median, f"above {MAX_STEP_S:g} s: {why}")
    return median


def _step_problem(path, first_line, column, median, reason) -> TaskFileError:
    return _problem(
        path,
        first_line + 1,
        column,
        f"the median time step, {median:.6g} s, is {reason}; check the time column and its "
        "unit (seconds)",
    )


def _first_jitter(time_s: np.ndarray, median: float, tolerance: float) -> int | None:
    """The first frame whose step from the previous one differs from ``median`` by more than
    ``tolerance``, or None."""
    step = np.diff(time_s)
    # Rounded subtraction is monotonic, so max(step) − median is the largest step − median.
    if step.max() - median > tolerance or median - step.min() > tolerance:
        return int(np.argmax(np.abs(step - median) > tolerance)) + 1
    return None


def printed_resolution_s(time_s: np.ndarray) -> float | None:
    """10^−d for the fewest decimals d (at most 9) that print every stamp exactly, or None."""
    for decimals in range(MAX_DECIMALS + 1):
        scaled = time_s * 10.0**decimals
        if np.abs(scaled).max() > 1e12:
            return None  # too many digits to tell from a double
        if np.abs(scaled - np.round(scaled)).max() <= 1e-3:
            return 10.0**-decimals
    return None


def _fitted_grid(time_s: np.ndarray) -> np.ndarray:
    """The uniform grid a + b·i that fits the stamps best (least squares)."""
    i = np.arange(time_s.size, dtype=float)
    b, a = np.polyfit(i, time_s, 1)
    return a + b * i


def _rounded_grid(time_s: np.ndarray, median: float, resolution: float) -> bool:
    """Whether the stamps are a uniform grid rounded to ``resolution``: its step is no
    multiple of the resolution (else rounding makes no jitter, and any is real), every step
    is within one printed unit of the median, and every stamp within half a unit (and 10 %
    for the fit's own error) of the best-fitting uniform grid."""
    grid = _fitted_grid(time_s)
    units = (grid[1] - grid[0]) / resolution
    if not 0.02 <= units - np.floor(units) <= 0.98:
        return False
    if _first_jitter(time_s, median, resolution * (1 + 1e-6)) is not None:
        return False
    return bool(np.abs(grid - time_s).max() <= 0.55 * resolution)


def uniform_time(
    time_s: np.ndarray, path: str, first_line: int, column: str, *, resample: bool
) -> tuple[np.ndarray, float, str | None, bool]:
    """(time stamps, step [s], note, resampled?): the stamps as they are when uniform (to the
    digits of a double), the uniform grid they round when they are rounded to their printed
    precision, the stamps as they are when uniform within 1 % otherwise, or (``resample``) the
    median-step grid to interpolate onto (module docstring); else refused as
    :func:`check_time` refuses them."""
    median = _increasing(time_s, path, first_line, column)
    if _first_jitter(time_s, median, EXACT_STEP * median) is None:
        return time_s, median, None, False  # uniform but for the last digits of a double
    within = _first_jitter(time_s, median, MAX_STEP_JITTER * median) is None
    # Rounded stamps (60 Hz with 4 decimals: steps 0.0167 and 0.0166) are taken as the grid
    # they round even when within 1 %: the median step is the rounded one, 0.2 % off.
    resolution = printed_resolution_s(time_s)
    if resolution is not None and _rounded_grid(time_s, median, resolution):
        grid = _fitted_grid(time_s)
        step = float(grid[1] - grid[0])
        note = (
            f"{path}: time stamps printed to {resolution:g} s: taken as the uniform grid "
            f"that fits them best, {step:.9g} s per frame"
        )
        return grid, step, note, False
    if within:
        return time_s, median, None, False
    if not resample:
        check_time(time_s, path, first_line, column)  # raises, naming the first bad step
    count = int(np.floor((time_s[-1] - time_s[0]) / median * (1 + 1e-12))) + 1
    note = (
        f"{path}: time stamps not uniform: {time_s.size} frames resampled by linear "
        f"interpolation to {count} frames of {median:.6g} s (motion.resample)"
    )
    return time_s[0] + median * np.arange(count), median, note, True


def check_range(
    angle_deg: np.ndarray,
    joint: str,
    column: str,
    path: str,
    first_line: int,
    *,
    tolerance_deg: float = 0.0,
    beyond: BeyondRange = "keep",
) -> str | None:
    """Refuse an angle more than ``tolerance_deg`` outside the joint's range of motion,
    naming the first such frame; keep or clamp (in place) the angles within the tolerance,
    and return a note counting them (None when every angle is in range)."""
    low, high = JOINT_LIMITS_DEG[joint]
    if angle_deg.min() >= low and angle_deg.max() <= high:  # reductions first (no temporaries)
        return None
    worst_low, worst_high = low - angle_deg.min(), angle_deg.max() - high
    if max(worst_low, worst_high) > tolerance_deg:
        outside = (angle_deg < low - tolerance_deg) | (angle_deg > high + tolerance_deg)
        i = int(np.argmax(outside))
        allowed = (
            f", by more than motion.range_tolerance_deg = {tolerance_deg:g}°"
            if tolerance_deg
            else ""
        )
        raise _problem(
            path,
            first_line + i,
            column,
            f"{joint} = {angle_deg[i]:.6g}° is outside the joint's range of motion, "
            f"{low:g}° to {high:g}°{allowed} (check the column mapping, motion.negate, "
            "motion.offset_deg and the angle unit)",
        )
    count = int(np.count_nonzero((angle_deg < low) | (angle_deg > high)))
    if beyond == "clamp":
        np.clip(angle_deg, low, high, out=angle_deg)
    return (
        f"{path}: {joint} (column {column}): {count} frame(s) outside the range of motion "
        f"{low:g}°…{high:g}° by up to {max(worst_low, worst_high):.4g}°, within the "
        f"{tolerance_deg:g}° tolerance: {'clamped' if beyond == 'clamp' else 'kept'}"
    )
