"""The recursive Newton–Euler algorithm of Khalil & Dombre [2]_ for the arm of [1]_, vectorised
over frames: joint torques from the joint angles, velocities and accelerations, the two links'
masses and inertias, gravity and the wrench on the hand.

The kernel is written out component by component for the structure of Table 3 (every
α = ±π/2, every d = 0, only r3 ≠ 0) and refuses to load for any other table. Its callers are
:func:`~ergofatigue.body.arm.inverse_dynamics` and
:func:`~ergofatigue.body.arm.inverse_dynamics_rows` (:mod:`~ergofatigue.body.arm.dynamics`),
which check the inputs first.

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

import numpy as np

from ergofatigue.body.anthropometry import ArmSegments
from ergofatigue.body.arm.geometry import (
    _COS_ALPHA,
    _SIN_ALPHA,
    DH_D_M,
    DH_R_PER_UPPER_ARM_LENGTH,
    DH_THETA_INI_RAD,
    HAND_ALONG_Z5,
)

# The vectorised Newton–Euler kernel below is written out component by component for the
# structure of Table 3 (every α = ±π/2, every d = 0, only r3 ≠ 0): that removes the generic
# 3x3 products, which would cost several times more. Refuse to run on any other table.
if not (
    np.all(_COS_ALPHA == 0.0)
    and np.all(np.abs(_SIN_ALPHA) == 1.0)
    and np.all(DH_D_M == 0.0)
    and np.all(np.flatnonzero(DH_R_PER_UPPER_ARM_LENGTH) == [2])
):  # pragma: no cover - guards edits of the tables of geometry.py
    raise RuntimeError("the arm's Newton-Euler kernel assumes the structure of Table 3")

_SA = tuple(float(v) for v in _SIN_ALPHA)


# --------------------------------------------------------------------------------------------
# Newton–Euler kernel. Vectors are tuples (x, y, z) of equal-length 1-D arrays (or scalars),
# one element per frame, so every operation is one vectorised numpy call and no 3x3 product is
# formed. Rotations use Table 3's α = ±π/2 (cos α = 0, sin α = sa = ±1):
#   j-1R_j = Rx(α)·Rz(θ) = [[c, -s, 0], [0, 0, -sa], [sa·s, sa·c, 0]].
# --------------------------------------------------------------------------------------------
def _to_child(v, c, s, ss, sc, sa):
    """``jR_{j-1}·v``: a vector from frame j-1 into frame j (ss = sa·s, sc = sa·c)."""
    vx, vy, vz = v
    return (c * vx + ss * vz, sc * vz - s * vx, vy if sa < 0.0 else -vy)


def _to_parent(v, c, s, ss, sc, sa):
    """``j-1R_j·v``: a vector from frame j into frame j-1."""
    vx, vy, vz = v
    return (c * vx - s * vy, vz if sa < 0.0 else -vz, ss * vx + sc * vy)


def _link_wrench(mass, ms_z, j_transverse, j_axial, w, wd, a):
    """Newton–Euler force and moment (about the link origin) of an axisymmetric link.

    [2]: ``F = m·a + ω̇×MS + ω×(ω×MS)``, ``N = J·ω̇ + ω×(J·ω) + MS×a`` with the first moment
    ``MS = (0, 0, ms_z)`` and the inertia about the origin ``J = diag(jt, jt, ja)``, all in
    the link frame; ``a`` is the origin's acceleration minus gravity.
    """
    wx, wy, wz = w
    wdx, wdy, wdz = wd
    ax, ay, az = a
    wxz = wx * wz
    wyz = wy * wz
    force = (
        mass * ax + ms_z * (wdy + wxz),
        mass * ay + ms_z * (wyz - wdx),
        mass * az - ms_z * (wx * wx + wy * wy),
    )
    spin = j_axial - j_transverse
    moment = (
        j_transverse * wdx - ms_z * ay + spin * wyz,
        j_transverse * wdy + ms_z * ax - spin * wxz,
        j_axial * wdz,
    )
    return force, moment


def _rotations(q):
    """Per joint, the terms ``(c, s, ss, sc, sa)`` of ``j-1R_j`` that :func:`_to_child` and
    :func:`_to_parent` take, for q a (5, n) array; ``ss = sa·s`` and ``sc = sa·c``."""
    theta = q + DH_THETA_INI_RAD[:, None]
    cos_t = np.cos(theta)
    sin_t = np.sin(theta)
    rot = []
    for j, sa in enumerate(_SA):
        c, s = cos_t[j], sin_t[j]
        # sa = ±1, so sa·s and sa·c are a sign flip of s and c rather than a product.
        rot.append((c, s, s if sa > 0.0 else -s, c if sa > 0.0 else -c, sa))
    return rot


def _outward_recursion(rot, qd, qdd, bodies, minus_gravity, force_env, moment_env):
    """Forward (outward) recursion of [2]: the Newton–Euler wrenches of links 3 and 5.

    From the base outward, each frame j gets its angular velocity ``ω_j``, angular
    acceleration ``ω̇_j`` and origin acceleration ``a_j``, all in frame j ([2]'s outward
    equations in modified DH notation, joints revolute):

    * ``ω_j = jR_{j-1}·ω_{j-1} + q̇_j·z``
    * ``ω̇_j = jR_{j-1}·ω̇_{j-1} + q̈_j·z + (jR_{j-1}·ω_{j-1}) × (q̇_j·z)``
    * ``a_j = jR_{j-1}·(a_{j-1} + ω̇_{j-1} × P_j + ω_{j-1} × (ω_{j-1} × P_j))``

    Gravity enters as a base acceleration ``a_0 = -g``, which gives every link its weight
    without a separate gravity term. The environment's force and moment on the hand are
    carried along to frame 5 with the same rotations.

    Returns
    -------
    tuple
        ``(force3, moment3), (force5, moment5), force_env, moment_env``: link 3's and link 5's
        :func:`_link_wrench` in their own frames, and the hand's external force and moment
        in frame 5 (``None`` where not given).
    """
    (m3, ms3, jt3, ja3, py3), (m5, ms5, jt5, ja5, _) = bodies
    w = (0.0, 0.0, qd[0])
    wd = (0.0, 0.0, qdd[0])
    a = _to_child(minus_gravity, *rot[0])
    f_env = None if force_env is None else _to_child(force_env, *rot[0])
    n_env = None if moment_env is None else _to_child(moment_env, *rot[0])
    for j in range(1, 5):
        if j == 2:
            # Origin 3 (the elbow) sits at P3 = (0, py3, 0) in frame 2, so its acceleration
            # adds wd × P3 + w × (w × P3) to that of origin 2 (the shoulder).
            wx, wy, wz = w
            a = (
                a[0] + py3 * (wx * wy - wd[2]),
                a[1] - py3 * (wx * wx + wz * wz),
                a[2] + py3 * (wd[0] + wy * wz),
            )
        w_in = _to_child(w, *rot[j])
        wd_in = _to_child(wd, *rot[j])
        w = (w_in[0], w_in[1], w_in[2] + qd[j])
        wd = (wd_in[0] + w_in[1] * qd[j], wd_in[1] - w_in[0] * qd[j], wd_in[2] + qdd[j])
        a = _to_child(a, *rot[j])
        if f_env is not None:
            f_env = _to_child(f_env, *rot[j])
        if n_env is not None:
            n_env = _to_child(n_env, *rot[j])
        if j == 2:
            wrench3 = _link_wrench(m3, ms3, jt3, ja3, w, wd, a)
    return wrench3, _link_wrench(m5, ms5, jt5, ja5, w, wd, a), f_env, n_env


def _inward_recursion(rot, wrench3, wrench5, f_env, n_env, force_axial, py3, d_tool):
    """Backward (inward) recursion of [2]: joint torques from the link wrenches.

    From the hand inward, ``f_j`` and ``n_j`` are the force and moment link j-1 exerts on
    link j at origin j, in frame j ([2]'s inward equations):

    * ``f_j = F_j + jR_{j+1}·f_{j+1}``
    * ``n_j = N_j + jR_{j+1}·n_{j+1} + P_{j+1} × (jR_{j+1}·f_{j+1})``
    * ``τ_j = n_j · z_j``

    Links 1, 2 and 4 are massless (no F, N) and only P3 ≠ 0. At link 5 the environment's
    force (at the tool point (0, 0, -d)) and moment on the hand, in frame 5, enter with a
    minus sign ([2] adds the wrench the link exerts on the environment); the axial force acts
    along +z5 through the elbow.

    Returns
    -------
    tuple of five arrays
        ``τ1..τ5`` [N·m] about +z_j.
    """
    (force3, moment3), (force5, moment5) = wrench3, wrench5
    f5 = [force5[0], force5[1], force5[2] - force_axial]
    n5 = list(moment5)
    if f_env is not None:
        # Moment about the elbow of a force at the tool point (0, 0, -d): (d·f_y, -d·f_x, 0).
        f5 = [f5[0] - f_env[0], f5[1] - f_env[1], f5[2] - f_env[2]]
        n5 = [n5[0] - d_tool * f_env[1], n5[1] + d_tool * f_env[0], n5[2]]
    if n_env is not None:
        n5 = [n5[0] - n_env[0], n5[1] - n_env[1], n5[2] - n_env[2]]

    f4 = _to_parent(f5, *rot[4])
    n4 = _to_parent(n5, *rot[4])

    f4_in3 = _to_parent(f4, *rot[3])
    n4_in3 = _to_parent(n4, *rot[3])
    f3 = (force3[0] + f4_in3[0], force3[1] + f4_in3[1], force3[2] + f4_in3[2])
    n3 = (moment3[0] + n4_in3[0], moment3[1] + n4_in3[1], moment3[2] + n4_in3[2])

    f3_in2 = _to_parent(f3, *rot[2])
    n3_in2 = _to_parent(n3, *rot[2])
    # n2 = 2R3·n3 + P3 × (2R3·f3) with P3 = (0, py3, 0).
    n2 = (n3_in2[0] + py3 * f3_in2[2], n3_in2[1], n3_in2[2] - py3 * f3_in2[0])

    # P2 = 0, so n1 = 1R2·n2; only its z component is needed.
    _, _, ss1, sc1, _ = rot[1]
    tau1 = ss1 * n2[0] + sc1 * n2[1]
    return tau1, n2[2], n3[2], n4[2], n5[2]


def _rnea_block(q, qd, qdd, bodies, minus_gravity, force_env, moment_env, force_axial):
    """Joint torques for one block of frames; q, qd, qdd are (5, n) arrays (n may be 1).

    The recursive Newton–Euler algorithm of [2]: :func:`_outward_recursion` then
    :func:`_inward_recursion`, both with the rotations of :func:`_rotations`.
    """
    rot = _rotations(q)
    wrench3, wrench5, f_env, n_env = _outward_recursion(
        rot, list(qd), list(qdd), bodies, minus_gravity, force_env, moment_env
    )
    (*_, py3), (*_, d_tool) = bodies
    return _inward_recursion(rot, wrench3, wrench5, f_env, n_env, force_axial, py3, d_tool)


def _body_parameters(segments, tool_distance_m, held_mass_kg):
    """Mass, first moment and inertia about the link origin of links 3 and 5 ([2], Eq. 9).

    Scalars for one arm; arrays of one value per frame for a sequence of arms (the kernel is
    elementwise, so different workers and loads are evaluated in one pass).
    """
    if isinstance(segments, ArmSegments):

        def value(of):
            return of(segments)
    else:

        def value(of):
            return np.array([of(arm) for arm in segments])

    upper_mass, upper_length = (
        value(lambda a: a.upper_arm.mass_kg),
        value(lambda a: a.upper_arm.length_m),
    )
    fore_mass = value(lambda a: a.forearm.mass_kg)
    # Link 3's origin is the elbow and z3 points to the shoulder, which is at (0, 0, h_u):
    # the upper arm's centre of mass is at z = h_u - (its distance from the shoulder).
    z_u = upper_length - value(lambda a: a.upper_arm.com_from_proximal_m)
    link3 = (
        upper_mass,
        upper_mass * z_u,
        value(lambda a: a.upper_arm.inertia_kgm2[0, 0]) + upper_mass * z_u**2,  # parallel axes
        value(lambda a: a.upper_arm.inertia_kgm2[2, 2]),
        -DH_R_PER_UPPER_ARM_LENGTH[2] * upper_length * _SA[2],  # P3_y = -r3·sin α3
    )
    # Link 5's origin is the elbow and the hand is along -z5: forearm centre of mass at
    # z = -c_f, held point mass at z = -d (on the axis, so no axial inertia).
    z_f = HAND_ALONG_Z5 * value(lambda a: a.forearm.com_from_proximal_m)
    z_load = HAND_ALONG_Z5 * tool_distance_m
    link5 = (
        fore_mass + held_mass_kg,
        fore_mass * z_f + held_mass_kg * z_load,
        value(lambda a: a.forearm.inertia_kgm2[0, 0])
        + fore_mass * z_f**2
        + held_mass_kg * z_load**2,
        value(lambda a: a.forearm.inertia_kgm2[2, 2]),
        tool_distance_m,
    )
    return link3, link5


def _kernel_in_chunks(rows, bodies, gravity, wrench, axial, chunk_size, out) -> None:
    """Run the Newton–Euler kernel chunk by chunk into ``out`` (5, N).

    Each chunk's rows are made contiguous (a no-op for contiguous rows; a copy of the chunk for
    strided ones, such as the transpose of an (N, 5) array), which keeps the kernel's
    elementwise numpy calls fast; values of one column (constants) broadcast.
    """
    n_frames = out.shape[1]
    minus_gravity = tuple(-float(g) for g in gravity)

    def cut(v, chunk):
        if np.ndim(v) == 0 or np.shape(v)[-1] == 1:
            return v
        return np.ascontiguousarray(v[..., chunk])

    for start in range(0, n_frames, chunk_size):
        chunk = slice(start, min(start + chunk_size, n_frames))
        q, qd, qdd = (cut(r, chunk) for r in rows)
        f_env, n_env = (
            None if v is None else tuple(cut(v, chunk))
            for v in (wrench.get("force_on_hand_base_n"), wrench.get("moment_on_hand_base_nm"))
        )
        torques = _rnea_block(
            q,
            qd,
            qdd,
            tuple(tuple(cut(v, chunk) for v in link) for link in bodies),
            minus_gravity,
            f_env,
            n_env,
            cut(axial, chunk) if axial.size > 1 else axial,
        )
        for j, tau_j in enumerate(torques):
            out[j, chunk] = tau_j
