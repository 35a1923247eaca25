"""Joint torques of the arm by inverse dynamics: :func:`inverse_dynamics` for (N, 5) inputs and
:func:`inverse_dynamics_rows` for inputs held joint by joint, with the checks of their inputs
(shapes, and the number of frames each one implies). Both run the Newton–Euler kernel of
:mod:`~ergofatigue.body.arm.newton_euler` chunk by chunk.

Torques follow the conventions of :mod:`ergofatigue.body.arm`: ``τ_j`` is the torque the muscles
about joint j must produce, about +z_j, in the DH sign convention (negative τ1 is a
shoulder-flexion torque and negative τ4 an elbow-flexion torque).

References
----------
.. [1] Ma L., Chablat D., Bennis F., Zhang W., Guillaume F. A new muscle fatigue and recovery
   model and its ergonomics application in human simulation. Virtual and Physical Prototyping
   5(3):123-137, 2010. Section 4.2–4.4, Table 3, Eq. (6)–(9), Table 5. Errata as in
   ``docs/paper-notes.md``.
.. [2] Khalil W., Dombre E. Modeling, Identification and Control of Robots. Hermes Penton, 2002
   (cited as [KD1] in [1]). Newton–Euler inverse dynamics in modified DH notation.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ergofatigue.body.anthropometry import ArmSegments
from ergofatigue.body.arm.geometry import GRAVITY_BASE_M_S2, _as_rows
from ergofatigue.body.arm.newton_euler import _body_parameters, _kernel_in_chunks


def _per_frame_count(value, name: str) -> int | None:
    """``None`` for a scalar, the length of a 1-D array; ValueError otherwise."""
    ndim = np.ndim(value)
    if ndim == 0:
        return None
    if ndim != 1:
        raise ValueError(f"{name}: expected a scalar or shape (N,), got {np.shape(value)}")
    return len(value)


def _per_frame_counts(
    segments, tool_distance_m, held_mass_kg, force_along_forearm_n
) -> dict[str, int | None]:
    """Per arm parameter of :func:`inverse_dynamics`, its number of per-frame values, ``None``
    for one value for every frame (an :class:`ArmSegments`, a scalar); ValueError otherwise."""
    return {
        "segments": None if isinstance(segments, ArmSegments) else len(segments),
        "tool_distance_m": _per_frame_count(tool_distance_m, "tool_distance_m"),
        "held_mass_kg": _per_frame_count(held_mass_kg, "held_mass_kg"),
        "force_along_forearm_n": _per_frame_count(force_along_forearm_n, "force_along_forearm_n"),
    }


def _hand_wrench(force_on_hand_base_n, moment_on_hand_base_nm) -> dict:
    """The external force and moment on the hand that were given, by parameter name."""
    given = {
        "force_on_hand_base_n": force_on_hand_base_n,
        "moment_on_hand_base_nm": moment_on_hand_base_nm,
    }
    return {name: value for name, value in given.items() if value is not None}


def inverse_dynamics(
    q_rad,
    qd_rad_s,
    qdd_rad_s2,
    segments: ArmSegments | Sequence[ArmSegments],
    *,
    tool_distance_m,
    held_mass_kg=0.0,
    force_on_hand_base_n=None,
    moment_on_hand_base_nm=None,
    force_along_forearm_n=0.0,
    gravity_m_s2=GRAVITY_BASE_M_S2,
    chunk_size: int = 8_192,
) -> np.ndarray:
    """Joint torques [N·m] of the arm by recursive Newton–Euler ([1], Section 4.4; [2]).

    Solves ``τ = M(q)·q̈ + C(q, q̇)·q̇ + G(q) - J(q)ᵀ·w_env`` for the model of [1]: upper-arm
    cylinder on link 3 and forearm-with-hand cylinder on link 5 (Eq. 7–9, centres of mass at
    mid-length, Eq. 9 inertias), links 1, 2, 4 massless, plus an optional held point mass and an
    external wrench at the tool point. Geometry: Table 3 with the corrected Eq. (6)
    (:mod:`ergofatigue.body.arm`). Vectorised over frames; loops run over the 5 joints and over
    chunks only.

    Parameters
    ----------
    q_rad, qd_rad_s, qdd_rad_s2 : array_like, shape (5,) or (N, 5)
        DH joint angles [rad], velocities [rad/s] and accelerations [rad/s²]. A (5,) input is
        broadcast against (N, 5) ones.
    segments : ArmSegments or sequence of N ArmSegments
        Arm cylinders (:func:`ergofatigue.body.anthropometry.arm_segments`); a sequence gives each
        frame its own arm (a batch of different workers).
    tool_distance_m : float or array_like, shape (N,)
        Distance [m] from the elbow to the tool point along the forearm toward the hand
        (:func:`default_tool_distance_m`: h_f + 0.02 m in Table 5).
    held_mass_kg : float or array_like, shape (N,), optional
        Rigid point mass [kg] held at the tool point: it has weight and inertia.
    force_on_hand_base_n : array_like, shape (3,) or (N, 3), optional
        Force [N] the environment applies on the hand at the tool point, base-frame axes.
    moment_on_hand_base_nm : array_like, shape (3,) or (N, 3), optional
        Moment [N·m] the environment applies on the hand, base-frame axes.
    force_along_forearm_n : float or array_like, shape (N,), optional
        Magnitude [N] of a force on the hand at the tool point along the forearm axis, pointing
        from the hand toward the elbow (+z5): the reaction felt when pushing a tool forward.
        Table 5 uses the half drilling force 24.525 N. Its line passes through the elbow, so it
        loads only the shoulder joints.
    gravity_m_s2 : array_like, shape (3,), optional
        Gravitational acceleration [m/s²] in the base frame; ``(0, 0, -9.81)`` as in [1].
    chunk_size : int, optional
        Frames processed at once. Temporaries take about 1 kB per frame of a chunk, on top
        of the (N, 5) result. The default keeps a chunk's working set (~8 MB) near the CPU
        caches: on the 2-core reference machine 8 192 frames per chunk ran about 1.5 times
        faster than 200 000 (``bench/bench_arm.py --chunk-size``). Results do not depend on it.

    Returns
    -------
    numpy.ndarray, shape (N, 5) or (5,)
        Torque τ_j [N·m] that the muscles of joint j must produce about +z_j, in the DH sign
        convention (negative τ1 = shoulder flexion, negative τ4 = elbow flexion). (5,) when
        every input is unbatched.

    Examples
    --------
    Table 5 of [1], 2.5 kg drill (static, 30° shoulder flexion, 90° elbow flexion):

    >>> from ergofatigue.body.anthropometry import arm_segments
    >>> from ergofatigue.body.arm import default_tool_distance_m, dh_angles_rad
    >>> arm = arm_segments(70.0, 1.70)
    >>> q = dh_angles_rad([30.0, 0.0, 0.0, 90.0, 0.0])
    >>> tau = inverse_dynamics(q, np.zeros(5), np.zeros(5), arm,
    ...                        tool_distance_m=default_tool_distance_m(arm),
    ...                        held_mass_kg=2.5, force_along_forearm_n=24.525)
    >>> np.round(tau[[0, 3]], 3).tolist()  # shoulder and elbow flexion torques
    [-23.043, -7.394]
    """
    rows = [
        _as_rows(v, name, 5)
        for v, name in ((q_rad, "q_rad"), (qd_rad_s, "qd_rad_s"), (qdd_rad_s2, "qdd_rad_s2"))
    ]
    batched = [np.ndim(v) == 2 for v in (q_rad, qd_rad_s, qdd_rad_s2)]
    wrench = {}
    for name, value in _hand_wrench(force_on_hand_base_n, moment_on_hand_base_nm).items():
        wrench[name] = _as_rows(value, name, 3).T  # (3, 1) or (3, N)
        batched.append(np.ndim(value) == 2)
    per_arm = [
        n
        for n in _per_frame_counts(
            segments, tool_distance_m, held_mass_kg, force_along_forearm_n
        ).values()
        if n is not None
    ]
    batched += [True] * len(per_arm)
    sizes = [r.shape[0] for r in rows] + [w.shape[1] for w in wrench.values()] + per_arm
    counts = set(sizes) - {1}
    if len(counts) > 1:
        raise ValueError(f"inputs disagree on the number of frames: {sorted(set(sizes))}")
    n_frames = counts.pop() if counts else 1
    tau = np.empty((n_frames, 5))
    q_rows, qd_rows, qdd_rows = (r.T for r in rows)
    inverse_dynamics_rows(
        q_rows,
        qd_rows,
        qdd_rows,
        segments,
        tool_distance_m=tool_distance_m,
        held_mass_kg=held_mass_kg,
        force_on_hand_base_n=wrench.get("force_on_hand_base_n"),
        moment_on_hand_base_nm=wrench.get("moment_on_hand_base_nm"),
        force_along_forearm_n=force_along_forearm_n,
        gravity_m_s2=gravity_m_s2,
        chunk_size=chunk_size,
        out=tau.T,
    )
    return tau if any(batched) else tau[0]


def inverse_dynamics_rows(
    q_rad,
    qd_rad_s,
    qdd_rad_s2,
    segments: ArmSegments | Sequence[ArmSegments],
    *,
    tool_distance_m,
    held_mass_kg=0.0,
    force_on_hand_base_n=None,
    moment_on_hand_base_nm=None,
    force_along_forearm_n=0.0,
    gravity_m_s2=GRAVITY_BASE_M_S2,
    chunk_size: int = 8_192,
    out: np.ndarray | None = None,
) -> np.ndarray:
    """:func:`inverse_dynamics` for inputs held joint by joint: one row per joint, one column
    per frame, and the torques returned the same way.

    The Newton–Euler kernel works on one contiguous row per vector component; a caller that
    already holds its series as rows (:mod:`ergofatigue.pipeline.recording` builds them so) skips the
    transposes into and out of the kernel that :func:`inverse_dynamics` makes for (N, 5)
    inputs. Same kernel, same operations per frame: the torques equal
    ``inverse_dynamics(q_rad.T, qd_rad_s.T, qdd_rad_s2.T, ...).T`` exactly.

    Parameters
    ----------
    q_rad, qd_rad_s, qdd_rad_s2 : array_like, shape (5, N)
        DH joint angles [rad], velocities [rad/s] and accelerations [rad/s²], row j for q_(j+1).
    segments, tool_distance_m, gravity_m_s2
        As :func:`inverse_dynamics`.
    held_mass_kg : float or array_like, shape (N,), optional
        Point mass [kg] held at the tool point, constant or per frame (a load schedule changes
        it between frames; per frame, the frames need not be split by mass).
    force_on_hand_base_n, moment_on_hand_base_nm : array_like, shape (3,) or (3, N), optional
        Force [N] at the tool point and moment [N·m] on the hand, base-frame axes: constant, or
        one row per component.
    force_along_forearm_n : float or array_like, shape (N,), optional
        As :func:`inverse_dynamics` (+z5, through the elbow).
    chunk_size : int, optional
        Frames per kernel call (working set near the CPU caches; see :func:`inverse_dynamics`).
        Results do not depend on it.
    out : numpy.ndarray, shape (5, N), optional
        Where to write the torques (each row may be a strided view of a larger array).

    Returns
    -------
    numpy.ndarray, shape (5, N)
        Torque τ_j [N·m] about +z_j in the DH sign convention, row j for joint j + 1.
    """
    rows = [np.asarray(v, dtype=np.float64) for v in (q_rad, qd_rad_s, qdd_rad_s2)]
    for name, value in zip(("q_rad", "qd_rad_s", "qdd_rad_s2"), rows, strict=True):
        if value.ndim != 2 or value.shape[0] != 5:
            raise ValueError(f"{name}: expected shape (5, N), got {value.shape}")
    per_frame = _per_frame_counts(segments, tool_distance_m, held_mass_kg, force_along_forearm_n)
    wrench = {}
    for name, value in _hand_wrench(force_on_hand_base_n, moment_on_hand_base_nm).items():
        array = np.asarray(value, dtype=np.float64)
        # A constant vector as (3, 1): it broadcasts in the kernel like the other rows.
        array = array.reshape(3, 1) if array.shape == (3,) else array
        if array.ndim != 2 or array.shape[0] != 3:
            raise ValueError(f"{name}: expected shape (3,) or (3, N), got {array.shape}")
        wrench[name] = array
    # N is q_rad's frames; inputs of one column (constants) broadcast (N may be 0).
    others = [r.shape[1] for r in rows] + [w.shape[1] for w in wrench.values()]
    others += [c for c in per_frame.values() if c is not None]
    n_frames = rows[0].shape[1] if rows[0].shape[1] != 1 else max([1, *others])
    for name, value in zip(("qd_rad_s", "qdd_rad_s2"), rows[1:], strict=True):
        if value.shape[1] not in (1, n_frames):
            raise ValueError(f"{name}: expected shape (5, N) like q_rad, got {value.shape}")
    for name, array in wrench.items():
        if array.shape[1] not in (1, n_frames):
            raise ValueError(f"{name}: expected shape (3,) or (3, {n_frames}), got {array.shape}")
    for name, count in per_frame.items():
        if count not in (None, n_frames):
            kind = "a sequence of" if name == "segments" else "a scalar or shape"
            raise ValueError(f"{name}: expected {kind} ({n_frames},), got {count} values")
    gravity = np.asarray(gravity_m_s2, dtype=np.float64)
    if gravity.shape != (3,):
        raise ValueError(f"gravity_m_s2: expected shape (3,), got {gravity.shape}")
    if chunk_size < 1:
        raise ValueError(f"chunk_size: must be at least 1, got {chunk_size}")
    if out is None:
        out = np.empty((5, n_frames))
    elif out.shape != (5, n_frames):
        raise ValueError(f"out: expected shape (5, {n_frames}), got {out.shape}")
    _kernel_in_chunks(
        rows,
        _body_parameters(segments, tool_distance_m, held_mass_kg),
        gravity,
        wrench,
        np.asarray(force_along_forearm_n, dtype=np.float64).reshape(-1),
        chunk_size,
        out,
    )
    return out
