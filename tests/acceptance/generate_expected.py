#!/usr/bin/env python3
"""
tests/acceptance/generate_expected.py -- expected values for tests/test_acceptance.cpp.

Every number comes from the Python reference tests/reference/dualq_reference.py (numpy, one
function per formula of Goldman's book, each citing its section), never from the C++ library.
The script prints a C++ header of fixed inputs and expected outputs, one small table per
section of the book (see tests/reference/README.md for the virtual environment):

    python3 tests/acceptance/generate_expected.py > tests/acceptance/expected_values.hpp

Storage conventions of the tables (all plain doubles, the test casts to T):
  quaternion        {w, x, y, z}                       (scalar first, m O + v)
  dual quaternion   {real w,x,y,z, dual w,x,y,z}       (q0 then q1)
  dual number       {real, dual}
  point             {x, y, z, mass}  = weighted position then mass (mass-point (m p; m))
  plane             {Nx, Ny, Nz, d}  (N.x + d = 0)
  line              {vx, vy, vz, mx, my, mz}  (Pluecker, m = p x v)
  mat4              16 entries ROW-major (m(row, col) = a[4*row + col])
  mat8              64 entries ROW-major
  multivector       16 coefficients indexed by blade bitmask, bit i <-> e_i
                    (e0 = bit 0, e1 = bit 1, e2 = bit 2, e3 = bit 3; blade e_{i<j<..} in
                    increasing index order, e.g. index 0b1101 = e023, 0b0110 = e12)
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "reference"))
import dualq_reference as ref  # noqa: E402
from dualq_reference import DQ, Dual, Q  # noqa: E402

OUT = []


def lit(x):
    x = float(x)
    if x == 0.0:
        return "0.0"
    r = repr(x)
    if "e" not in r and "." not in r and "inf" not in r and "nan" not in r:
        r += ".0"
    return r


def flat(v):
    if isinstance(v, (list, tuple, np.ndarray)):
        out = []
        for e in v:
            out.extend(flat(e))
        return out
    if isinstance(v, Dual):
        return [v.a, v.b]
    if isinstance(v, DQ):
        return list(v.as8())
    return [float(v)]


def table(name, rows, comment=""):
    """rows: list of lists (each flattened).  Emits double name[R][C]."""
    rows = [flat(r) for r in rows]
    n = len(rows[0])
    assert all(len(r) == n for r in rows), name
    if comment:
        OUT.append(f"// {comment}")
    body = ",\n    ".join("{" + ", ".join(lit(x) for x in r) + "}" for r in rows)
    OUT.append(f"inline constexpr double {name}[{len(rows)}][{n}] = {{\n    {body}}};")


def row(name, values, comment=""):
    values = flat(values)
    if comment:
        OUT.append(f"// {comment}")
    OUT.append(f"inline constexpr double {name}[{len(values)}] = {{{', '.join(lit(x) for x in values)}}};")


def section(title):
    OUT.append("")
    OUT.append("// " + "-" * 90)
    OUT.append(f"// {title}")
    OUT.append("// " + "-" * 90)


def mv16(M):
    """standard-part coefficients indexed by bitmask (raises on a surviving 1/eps)"""
    s = M.std()
    return [float(s.get(k, 0.0)) for k in range(16)]


def laurent16(M, k):
    """coefficient of eps^k of every blade"""
    out = []
    for b in range(16):
        v = M.d.get(b)
        if v is None:
            out.append(0.0)
        elif isinstance(v, ref.Laurent):
            out.append(v.coef(k))
        else:
            out.append(float(v) if k == 0 else 0.0)
    return out


def pt(X):
    return list(ref.qv(X.q1)) + [X.q0[0]]


def pl(X):
    N, d = ref.plane_coords(X)
    return list(N) + [d]


def ln(X):
    v, m = ref.line_coords(X)
    return list(v) + list(m)


rng = np.random.default_rng(1729)


def rv(scale=1.0):
    return np.round(rng.uniform(-scale, scale, size=3), 3)


def unit_r():
    v = rng.normal(size=3)
    return np.round(v / np.linalg.norm(v), 6)


# =============================================================================
section("Goldman sec. 1.1 dual numbers: {a, b} -> f(a + b eps)")
duals = [(0.7, -1.3), (2.5, 0.4), (0.3, 2.0)]
rows = []
for a, b in duals:
    x = Dual(a, b)
    rows.append([a, b, ref.dsqrt(x), ref.dsin(x), ref.dcos(x), ref.dtan(x), ref.dexp(x), ref.dlog(x),
                 x.inverse(), x ** 2.5, x ** 3, ref.dacos(Dual(a / 3.0, b))])
table("dual_functions", rows,
      "a, b, sqrt, sin, cos, tan, exp, log, inverse, pow(x, 2.5), pow(x, 3), acos(a/3 + b eps)  (each {real, dual})")
rows = []
for (a, b), (c, d) in [((0.7, -1.3), (2.5, 0.4)), ((-1.5, 0.25), (0.5, -2.0)), ((0.3, 2.0), (-0.8, 1.1))]:
    x, y = Dual(a, b), Dual(c, d)
    rows.append([x, y, x + y, x - y, x * y, x / y, ref.datan2(x, y)])
table("dual_binary", rows, "x, y, x+y, x-y, x*y, x/y, atan2(y = x, x = y)  i.e. atan2(first, second)")
rows = []
for (a, b), (c, d) in [((2.5, 0.4), (0.7, -1.3)), ((0.3, 2.0), (1.5, 0.2))]:
    x, y = Dual(a, b), Dual(c, d)
    rows.append([x, y, ref.dpow(x, y)])
table("dual_pow_dual", rows, "x, y, pow(x, y) = exp(y log x)")

# =============================================================================
section("Goldman sec. 1.2.1 quaternions")
qa = Q(0.3, [-0.5, 0.8, 0.2])
qb = Q(-0.9, [0.4, 0.1, -0.6])
row("quat_p", qa)
row("quat_q", qb)
row("quat_pq", ref.qmul(qa, qb), "p q (Hamilton)")
row("quat_p_conj", ref.qconj(qa))
row("quat_dot", [ref.qdot(qa, qb), ref.qnorm2(qa), ref.qnorm(qa)], "p.q, |p|^2, |p|")
row("quat_p_inv", ref.qinv(qa))
row("quat_p_exp", ref.q_exp(qa))
row("quat_p_log", ref.q_log(qa))
row("quat_p_pow", ref.q_pow(qa, 0.35), "pow(p, 0.35) = exp(0.35 log p)")
ua, ub = qa / ref.qnorm(qa), qb / ref.qnorm(qb)
row("quat_unit_p", ua)
row("quat_unit_q", ub)
row("quat_slerp", [ref.slerp(ua, ub, 0.3), ref.slerp(ua, ub, 0.8)],
    "slerp(up, uq, 0.3), slerp(up, uq, 0.8)  (up.uq < 0: shortest path flips uq)")
axis = np.array([1.0, -2.0, 2.0]) / 3.0
row("quat_rotation", [1.2, axis, ref.q_rotation(1.2, axis)], "angle, unit axis, rotation(angle, axis)")
v0 = np.array([0.4, -1.1, 2.3])
row("quat_rotate", [v0, ref.rodrigues(1.2, axis) @ v0], "v, rotate(rotation(1.2, axis), v)")

# =============================================================================
section("Goldman sec. 1.2 dual quaternions (non-unit)")
P = DQ(Q(0.6, [-0.2, 0.9, 0.4]), Q(-0.3, [0.7, 0.1, -0.5]))
Qd = DQ(Q(-0.4, [0.3, -0.8, 0.5]), Q(0.2, [-0.6, 0.4, 0.9]))
row("dq_p", P)
row("dq_q", Qd)
row("dq_pq", P * Qd, "p q = p0 q0 + (p0 q1 + p1 q0) eps")
row("dq_p_plus_q", P + Qd)
row("dq_p_quaternion_conjugate", P.conj(), "q0* + q1* eps")
row("dq_p_dual_conjugate", P.dconj(), "q0 - q1 eps")
row("dq_p_combined_conjugate", P.cconj(), "q0* - q1* eps")
row("dq_dot_pq", P.dot(Qd), "dot(p, q) dual number")
row("dq_norm_squared_p", P.norm2())
row("dq_norm_p", P.norm())
row("dq_inverse_p", P.inverse())
row("dq_normalize_p", P.normalized(), "Goldman sec. 1.5.2 renormalization q/|q|")
row("dq_dual_scale", [Dual(1.5, -0.5), Dual(1.5, -0.5) * P], "dual number s, s * p")

# =============================================================================
section("Goldman sec. 1.3 geometry")
p1, p2, p3 = np.array([0.5, -1.0, 2.0]), np.array([1.5, 0.25, -0.5]), np.array([-1.0, 2.0, 0.75])
row("geo_points", [p1, p2, p3])
row("geo_dist_pp", [np.linalg.norm(p2 - p1)], "distance(p1, p2)")
N1, d1 = np.array([0.36, 0.48, 0.8]), -1.25
N2, d2 = np.array([-0.6, 0.0, 0.8]), 0.5
N3, d3 = np.array([0.0, 1.0, 0.0]), 2.0
row("geo_planes", [N1, d1, N2, d2, N3, d3], "three unit-normal planes N, d")
Pi1, Pi2, Pi3 = ref.dq_plane(N1, d1), ref.dq_plane(N2, d2), ref.dq_plane(N3, d3)
row("geo_signed_dist_p1_plane1", [ref.plane_point_signed_dist(Pi1, ref.dq_point(p1)),
                                  ref.plane_point_signed_dist(Pi1, ref.dq_point(p2))],
    "(N1.p + d1)/|N1| for p1, p2")
Nn, dn = np.array([0.0, 3.0, 4.0]), -10.0
row("geo_nonunit_plane", [Nn, dn, (Nn @ p1 + dn) / np.linalg.norm(Nn)], "plane with |N|=5 and signed dist of p1")
L1 = ref.dq_line_two_points(p1, p2)
L2 = ref.dq_line_two_points(p3, p1 + np.array([0.0, 0.0, 3.0]))
row("geo_line12", ln(L1), "join(p1, p2): v = p2 - p1, m = p1 x p2")
row("geo_line2", ln(L2), "second line (through p3 and p1 + 3 e_z)")
row("geo_dist_point_line", [ref.dist_point_line(L1, p3)], "distance(p3, line12)")
row("geo_dist_lines", [ref.dist_lines(L1, L2), ref.reciprocal_product(L1, L2)],
    "distance(line12, line2), reciprocal product")
Lpar = ref.dq_line(ref.qv(L1.q0) * 2.0, np.cross(p3, ref.qv(L1.q0) * 2.0))
row("geo_parallel_line", ln(Lpar), "line through p3 parallel to line12")
row("geo_dist_parallel", [ref.dist_lines(L1, Lpar)])
th, dd = ref.line_dual_angle(L1, L2)
A, Bq = ref.normalize_line(L1), ref.normalize_line(L2)
row("geo_dual_angle", [th, dd, A.dot(Bq)],
    "theta in [0, pi], signed d along v1 x v2, dual dot of the unit lines = cos(theta) - d sin(theta) eps")
row("geo_line_planes12", ln(ref.line_two_planes(Pi1, Pi2)), "intersect(plane1, plane2) = (N1 x N2, d1 N2 - d2 N1)")
row("geo_line_plane_meet", pt(ref.meet_line_plane(L1, Pi3)), "intersect(line12, plane3) mass-point (N.v, N x m - d v)")
row("geo_three_planes", pt(ref.meet_three_planes(Pi1, Pi2, Pi3)), "intersect(plane1, plane2, plane3) mass-point")
row("geo_plane_3pts", pl(ref.plane_three_points(p1, p2, p3)), "join(p1, p2, p3): N = (p2-p1)x(p3-p1), d = -N.p1")
row("geo_plane_line_point", pl(ref.plane_line_point(L1, p3)), "join(line12, p3): N = m + v x p, d = -m.p")
pm_ = 2.5
row("geo_dual_point", pl(ref.D(ref.dq_point(p1))), "dual_of(point p1) = plane p1.x + 1 = 0")
row("geo_dual_masspoint", pl(ref.D(ref.dq_point(p1 * pm_, pm_))), "dual_of(mass-point (2.5 p1; 2.5))")
row("geo_dual_plane", pt(ref.D(Pi1)), "dual_of(plane1) = mass-point d O + eps N")
row("geo_dual_line", ln(ref.D(L1)), "dual_of(line12) = (m, v)")
row("geo_line_parallel_planes", ln(ref.line_two_planes(ref.dq_plane(N1, d1), ref.dq_plane(N1, 3.0))),
    "intersect of parallel planes: line at infinity (v = 0)")
Lin = ref.dq_line_two_points(np.array([0, -2.0, 1.0]), np.array([1.0, -2.0, 4.0]))  # in plane y = -2
row("geo_line_in_plane3", ln(Lin), "a line lying in plane3 (y = -2)")
row("geo_meet_line_in_plane", pt(ref.meet_line_plane(Lin, Pi3)), "all-zero meet")
Lpp = ref.dq_line_two_points(np.array([0, 1.0, 1.0]), np.array([1.0, 1.0, 4.0]))  # parallel to plane3
row("geo_line_par_plane3", ln(Lpp))
row("geo_meet_line_par_plane", pt(ref.meet_line_plane(Lpp, Pi3)), "mass 0 meet")

# =============================================================================
section("Goldman sec. 1.4 rigid motions")
t0 = np.array([1.0, -2.0, 0.5])
row("mot_translation", [t0, ref.dq_translation(t0)], "t, translation(t) = O + eps t/2")
ax = np.array([2.0, 3.0, 6.0]) / 7.0
ang = 0.9
row("mot_rotation", [ang, ax, ref.dq_rotation(ang, ax)], "angle, unit axis, rotation(angle, axis)")
a_pt = np.array([1.0, 0.5, -1.5])
Lax = ref.dq_line(ax, np.cross(a_pt, ax))
row("mot_axis_line", [ln(Lax)], "axis line through a = (1, .5, -1.5) with direction ax: (u, a x u)")
row("mot_rotation_line", ref.dq_rotation_about_line(ang, ax, a_pt), "rotation(0.9, axis line)")
row("mot_screw", [ang, 1.75, ref.dq_screw(ang, 1.75, ax, a_pt)], "angle, distance, screw(angle, distance, axis line)")
S = ref.dq_screw(ang, 1.75, ax, a_pt)
Rm = ref.q_to_rotmatrix(S.q0)
tS = ref.dq_translation_vector(S)
x_pt = np.array([0.3, -0.7, 1.9])
x_vec = np.array([-1.2, 0.4, 0.6])
row("mot_inputs", [x_pt, x_vec], "a point x and a vector v")
row("mot_screw_point", ref.point_coords(ref.act_point(S, ref.dq_point(x_pt))), "transform(screw, point x)")
row("mot_screw_vector", ref.qv(ref.act_point(S, ref.dq_vector(x_vec)).q1), "transform(screw, vec v)")
row("mot_screw_plane", pl(ref.act_point(S, Pi1)), "transform(screw, plane1)")
row("mot_screw_line", ln(ref.act_line(S, L1)), "transform(screw, line12)")
row("mot_compose_point", ref.point_coords(ref.act_point(S * ref.dq_translation(t0), ref.dq_point(x_pt))),
    "transform(screw * translation(t0), x): the translation first")
row("mot_screw_mat", [Rm, tS], "R (row-major), t of the screw")
# screw parameters (Chasles)
th_s, d_s, u_s, m_s = ref.screw_params(S)
row("mot_to_screw", [th_s, d_s, u_s, m_s], "to_screw(screw): angle, distance, axis (u, m)")
G = ref.dq_from_rt(ref.q_rotation(2.4, np.array([0.0, 0.6, 0.8])), np.array([0.5, 1.0, -2.0]))
row("mot_general", G, "a general motion: rotation 2.4 about (0,.6,.8) then translation (.5,1,-2)")
row("mot_general_screw", list(ref.screw_params(G)[:2]) + list(ref.screw_params(G)[2]) + list(ref.screw_params(G)[3]))
Tpure = ref.dq_translation(np.array([0.0, 3.0, -4.0]))
row("mot_pure_translation_screw", list(ref.screw_params(Tpure)[:2]) + list(ref.screw_params(Tpure)[2]) + list(ref.screw_params(Tpure)[3]),
    "to_screw(translation(0,3,-4)): theta 0, d 5, u t/|t|, m 0")
Rpi = ref.dq_from_rt(ref.q_rotation(math.pi, np.array([1.0, 0.0, 0.0])), np.array([0.0, 2.0, 0.0]))
row("mot_half_turn", Rpi, "rotation by pi about x then translation (0,2,0): s = 0")
sp = ref.screw_params(Rpi)
row("mot_half_turn_screw", [sp[0], sp[1], sp[2], sp[3]])
# reflections
Pr = ref.dq_plane(N2, d2)
row("refl_point", ref.point_coords(ref.reflect_point(Pr, ref.dq_point(x_pt))), "reflect(plane2, point x)")
row("refl_masspoint", pt(ref.reflect_point(Pr, ref.dq_point(2.0 * x_pt, 2.0))), "reflect(plane2, mass-point (2x; 2))")
row("refl_vector", ref.qv(ref.reflect_point(Pr, ref.dq_vector(x_vec)).q1), "reflect(plane2, vec v)")
row("refl_plane", pl(ref.reflect_plane(Pr, Pi1)), "reflect(plane2, plane1)")
row("refl_line", ln(ref.reflect_line(Pr, L1)), "reflect(plane2, line12)")
q2r = ref.two_reflections_dq(Pi1, Pr)
row("refl_two", q2r, "reflect in plane1 then plane2 = plane2 plane1*")
row("refl_two_point", ref.point_coords(ref.act_point(q2r, ref.dq_point(x_pt))))
Ppar = ref.dq_plane(N2, -1.5)
row("refl_two_parallel", [ref.two_reflections_dq(Pr, Ppar), 2 * (d2 - (-1.5)) * N2],
    "plane2 then parallel plane (N2, -1.5): translation 2(d1 - d2) N")

# =============================================================================
section("Goldman sec. 1.5 eight dimensions")
row("mat8_left", ref.dq_left8(S), "left_matrix(screw) row-major")
row("mat8_right", ref.dq_right8(S), "right_matrix(screw) row-major")
row("mat8_point_sandwich", ref.dq_sandwich8_point(S), "L8(q) R8(q dagger)")
row("mat8_line_sandwich", ref.dq_sandwich8_line(S), "L8(q) R8(q*)")
Pn = DQ(S.q0 * 1.3 + np.array([0.01, -0.02, 0.0, 0.03]), S.q1 * 1.3 + np.array([0.05, 0.0, -0.04, 0.02]))
row("renorm_in_out", [Pn, Pn.normalized()], "drifted screw and its renormalization")

# =============================================================================
section("Goldman sec. 1.6 interpolation")
A0 = ref.dq_from_rt(ref.q_rotation(0.4, np.array([1.0, 0.0, 0.0])), np.array([0.0, 1.0, 0.0]))
A1 = ref.dq_from_rt(ref.q_rotation(2.1, np.array([0.0, 0.0, 1.0])), np.array([3.0, -1.0, 2.0]))
row("interp_ends", [A0, A1])
row("interp_sclerp", [ref.sclerp(A0, A1, 0.3), ref.sclerp(A0, A1, 0.75)], "sclerp(a, b, 0.3), sclerp(a, b, 0.75)")
row("interp_sclerp_neg", [ref.sclerp(A0, -A1, 0.3)], "sclerp(a, -b, 0.3): shortest path = sclerp(a, b, 0.3)")
row("interp_log", [ref.dq_log(A1)], "log(b) = (theta/2) u + eps((d/2) u + (theta/2) m)")
row("interp_pow", [ref.dq_pow(A1, 0.4), ref.dq_pow(A1, -1.5)], "pow(b, 0.4), pow(b, -1.5)")
xi = DQ(Q(0.0, [0.3, -0.4, 0.2]), Q(0.0, [0.5, 0.25, -0.1]))
row("interp_exp", [xi, ref.dq_exp(xi)], "xi, exp(xi)")
xi0 = DQ(Q(0.0), Q(0.0, [0.5, 0.25, -0.1]))
row("interp_exp_pure_dual", [xi0, ref.dq_exp(xi0)], "exp(eps b) = O + eps b")
Tt = ref.dq_translation(np.array([2.0, -1.0, 4.0]))
row("interp_translation", [Tt, ref.dq_log(Tt), ref.dq_pow(Tt, 0.25)], "T, log T = eps t/2, pow(T, 0.25)")
T1 = ref.dq_translation(np.array([-1.0, 3.0, 0.0]))
row("interp_sclerp_translations", [T1, ref.sclerp(Tt, T1, 0.4)], "sclerp(T, T1, 0.4): linear in t")
W = [0.2, 0.5, 0.3]
blend_in = [A0, A1, -ref.dq_translation(np.array([1.0, 1.0, 1.0]))]
row("interp_blend", [blend_in, W, ref.dlb(W, blend_in)], "three DQs (third negated), weights, blend")
row("interp_slerp_dq_reals", [ref.slerp(A0.q0, A1.q0, 0.6)], "quaternion slerp of the real parts at 0.6")

# =============================================================================
section("Goldman sec. 1.7 perspective")
E = np.array([0.5, 1.0, 6.0])
Qs = np.array([0.0, 0.0, 1.0])
Ns = ref.unit(np.array([0.0, 0.6, 0.8]))
hS = float((E - Qs) @ Ns)
row("persp_setup", [E, Ns, -float(Ns @ Qs), hS], "eye E, plane normal N, offset d = -N.Q, h")
Ppts = [np.array([0.3, -0.4, -2.0]), np.array([-1.0, 2.0, 0.5]), np.array([2.0, 0.5, -4.0])]
rows = []
for p in Ppts:
    Y = ref.dq_perspective(E, Qs, Ns, ref.dq_point(p))
    Z = ref.dq_pseudo_perspective(E, Qs, Ns, ref.dq_point(p))
    rows.append([p, pt(Y), pt(Z)])
table("persp_points", rows, "p, perspective mass-point (DQ construction = M_persp/h), pseudo mass-point (= M_pseudo/h)")
row("persp_matrix", ref.mat_perspective(E, Qs, Ns) / hS, "M_persp/h row-major")
row("persp_pseudo_matrix", ref.mat_pseudo_perspective(E, Qs, Ns) / hS, "M_pseudo/h row-major")
Pvan = E + np.array([1.0, 0.8, -0.6])     # (Pvan - E).N = 0.48 - 0.48 = 0
assert abs((Pvan - E) @ Ns) < 1e-14
row("persp_vanishing", [Pvan, pt(ref.dq_perspective(E, Qs, Ns, ref.dq_point(Pvan))),
                        pt(ref.dq_pseudo_perspective(E, Qs, Ns, ref.dq_point(Pvan)))],
    "P on the plane through E parallel to S: mass 0 images")
row("persp_eye", [pt(ref.dq_perspective(E, Qs, Ns, ref.dq_point(E))), pt(ref.dq_pseudo_perspective(E, Qs, Ns, ref.dq_point(E)))],
    "P = E: perspective zero vector, pseudo = direction N at infinity")
th_q = 1.1
row("persp_quaternion", [th_q, Ns, ref.quat_persp_q(th_q, Ns), ref.quat_persp_matrix(th_q, Ns)],
    "theta, N, q = cos(theta/2) O + sin(theta/2) N, 4x4 matrix of x -> q x q (row-major)")
row("persp_quaternion_points", [Ppts[0], ref.quat_perspective(E, Qs, Ns, Ppts[0])], "quaternion route, general position")

# =============================================================================
section("Goldman sec. 1.8 invariant planes / shears")
row("vis_rotation", [1.3, ax, ref.dq_left8(ref.dq_rotation(1.3, ax))], "angle, axis, L8(rotation)")
row("vis_translation_left8", ref.dq_left8(ref.dq_translation(t0)), "L8(translation(t0))")

# =============================================================================
section("Goldman sec. 1.9 matrices")
row("conv_to_mat4", [G, ref.dq_to_mat4(G)], "general motion and to_mat4 (row-major)")
Mpi = ref.dq_to_mat4(ref.dq_from_rt(ref.q_rotation(math.pi, np.array([0.0, 0.6, -0.8])), np.array([1.0, 2.0, 3.0])))
row("conv_half_turn", [Mpi, ref.mat4_to_dq(Mpi)], "180-degree rotation matrix and from_mat4 (up to sign)")

# =============================================================================
section("Part II ch 1: Cl(3,0) quaternion map, Hodge dual")
u3, v3, w3 = np.array([1.0, 2.0, -0.5]), np.array([0.3, -1.0, 2.0]), np.array([-0.7, 0.4, 1.1])
row("cl3_vectors", [u3, v3, w3])
row("cl3_det", [np.linalg.det(np.array([u3, v3, w3]).T)], "u ^ v ^ w = det[u v w] e123")
row("cl3_cross", ref.cl3_vector_coords(ref.cl3_cross(u3, v3)), "u x v = *(u ^ v)")

section("Part II ch 2: plane model Cl(3,0,1)")
row("pga_plane1", mv16(ref.pga_plane(N1, d1)), "plane1 = N.e + d e0")
row("pga_point_x", mv16(ref.pga_point(x_pt)), "point x = e123 - x1 e023 + x2 e013 - x3 e012")
row("pga_line12", mv16(ref.pga_line(*ref.line_coords(L1))), "line12 = v.(e23, e31, e12) + m.(e01, e02, e03)")
row("pga_translator", mv16(ref.pga_translator(t0)), "translator(t0) = 1 - e0 t/2")
row("pga_rotor", mv16(ref.pga_rotor(ang, ax)), "rotor(0.9, ax) = cos - sin (u1 e23 + u2 e31 + u3 e12)")
row("pga_motor_screw", mv16(ref.phi(S)), "phi(screw)")
row("pga_phi_P", mv16(ref.phi(P)), "phi(dq_p)")
row("pga_apply_point", mv16(ref.pga_apply(ref.phi(S), ref.pga_point(x_pt))), "phi(screw) X reverse: point x")
row("pga_apply_plane", mv16(ref.pga_apply(ref.phi(S), ref.pga_plane(N1, d1))), "... plane1")
row("pga_apply_line", mv16(ref.pga_apply(ref.phi(S), ref.pga_line(*ref.line_coords(L1)))), "... line12")
a_refl = ref.pga_plane(N2, d2)
row("pga_reflect_plane", mv16(ref.pga_reflect(a_refl, ref.pga_plane(N1, d1), 1)), "reflect in plane2: plane1 (-aXa)")
row("pga_reflect_line", mv16(ref.pga_reflect(a_refl, ref.pga_line(*ref.line_coords(L1)), 2)), "line12 (-aXa)")
row("pga_reflect_point", mv16(ref.pga_reflect(a_refl, ref.pga_point(x_pt), 3)), "point x (+aXa)")
row("pga_join", mv16(ref.pga_join(ref.pga_point(p1), ref.pga_point(p2))), "join(p1, p2) = regressive product p1 & p2")
row("pga_meet_planes", mv16(ref.pga_plane(N1, d1) ^ ref.pga_plane(N2, d2)), "plane1 ^ plane2")
row("pga_meet_three", mv16(ref.pga_plane(N1, d1) ^ ref.pga_plane(N2, d2) ^ ref.pga_plane(N3, d3)), "plane1 ^ plane2 ^ plane3")
row("pga_incidence", mv16(ref.pga_plane(N1, d1) ^ ref.pga_point(p1)), "plane1 ^ point p1 = (N.p + d) e0123")
row("pga_dual_point", mv16(ref.clifford_dual(ref.pga_point(x_pt))), "dual(point x) under the table D")
row("pga_dual_line", mv16(ref.clifford_dual(ref.pga_line(*ref.line_coords(L1)))), "dual(line12)")
row("pga_dual_scalar", mv16(ref.clifford_dual(ref.PGA.scalar(1.0))), "dual(1) = -e0123")
row("pga_reverse_phiP", mv16(ref.phi(P).reverse()), "reverse(phi(dq_p)) = phi(quaternion_conjugate(dq_p))")
row("pga_geometric_planes", mv16(ref.pga_plane(N1, d1) * ref.pga_plane(N2, d2)), "plane1 * plane2")
row("pga_inner_planes", mv16(ref.pga_plane(N1, d1).dot(ref.pga_plane(N2, d2))), "plane1 | plane2 = N1.N2")

section("Part II ch 3: point model e0^2 = 1/eps")
row("pm_point_x", mv16(ref.pm_point(x_pt)), "point x = e0 + x")
row("pm_masspoint", mv16(ref.pm_point(2.0 * x_pt, 2.0)), "mass-point (2x; 2) = 2 e0 + 2x")
row("pm_plane1", mv16(ref.pm_plane(N1, d1)), "plane1 = d e123 - e0123 N")
row("pm_line12", mv16(ref.pm_line(*ref.line_coords(L1))), "line12 = v.(e01,e02,e03) + m.(e23,e31,e12)")
row("pm_join2", mv16(ref.pm_point(p1) ^ ref.pm_point(p2)), "p1 ^ p2 (the line p1 -> p2)")
row("pm_join3", mv16(ref.pm_point(p1) ^ ref.pm_point(p2) ^ ref.pm_point(p3)), "p1 ^ p2 ^ p3 = -pm_plane(N, -N.p1)")
TR = ref.pm_translator(t0)
row("pm_translator", [laurent16(TR, 0), laurent16(TR, 1)], "translator(t0): eps^0 and eps^1 coefficients (1 + (eps/2) t e0)")
V = ref.pm_reflect_versor(N2, d2)
row("pm_reflector", [laurent16(V, 0), laurent16(V, 1)], "reflector(plane2): N + eps d e0, eps^0 and eps^1")
row("pm_motor_point", mv16(ref.pm_apply(ref.chi(S), ref.pm_point(x_pt))), "screw applied to point x (standard part)")
row("pm_motor_plane", mv16(ref.pm_apply(ref.chi(S), ref.pm_plane(N1, d1))), "screw applied to plane1")
row("pm_motor_line", mv16(ref.pm_apply(ref.chi(S), ref.pm_line(*ref.line_coords(L1)))), "screw applied to line12")
row("pm_translate_vector", mv16(ref.pm_apply(TR, ref.pm_vector(x_vec))), "translator fixes vectors")
row("pm_reflect_point", mv16(ref.pm_reflect(V, ref.pm_point(x_pt), 1)), "reflect point x in plane2 (-VXV)")
row("pm_reflect_line", mv16(ref.pm_reflect(V, ref.pm_line(*ref.line_coords(L1)), 2)), "line12 (+VXV)")
row("pm_reflect_plane", mv16(ref.pm_reflect(V, ref.pm_plane(N1, d1), 3)), "plane1 (+VXV)")
row("pm_dual_point", mv16(ref.clifford_dual(ref.pm_point(x_pt))), "D(e0 + x) = e123 - e0123 x")
row("pm_meet_planes", mv16(ref.pm_meet_planes(ref.pm_plane(N1, d1), ref.pm_plane(N2, d2))), "meet of plane1, plane2")
PP = ref.pm_point(p1) * ref.pm_point(p1)
row("pm_point_square", [PP.d[0].coef(-1), PP.d[0].coef(0)], "P*P = 1/eps + |p|^2: eps^-1 and eps^0 scalar parts")
Dpq = ref.pm_point(p1) - ref.pm_point(p2)
row("pm_diff_square", mv16(Dpq * Dpq), "(P - Q)^2 = |p - q|^2 (finite)")


# =============================================================================
section("edge cases: small angles, rotation > pi, extrapolation, flipped screen")
Ssmall = ref.dq_screw(1e-5, 2.0, ax, a_pt)
sp = ref.screw_params(Ssmall)
row("edge_small_screw", [Ssmall, sp[0], sp[1], sp[2], sp[3]], "screw(1e-5, 2, axis line) and its to_screw (angle, d, u, m)")
row("edge_small_pow", ref.dq_pow(Ssmall, 0.5), "pow(small screw, 0.5)")
Big = ref.dq_from_rt(ref.q_rotation(4.0, np.array([0.0, 0.6, 0.8])), np.array([1.0, -1.0, 0.5]))
assert Big.q0[0] < 0
row("edge_big", [Big, ref.dq_log(Big), ref.dq_pow(Big, 0.5)],
    "rotation by 4 rad (scal q0 < 0), log (reference: no negation, theta = 4), pow(., 0.5)")
spb = ref.screw_params(Big)
row("edge_big_screw", [spb[0], spb[1], spb[2], spb[3]], "to_screw: theta = 4 in [0, 2pi)")
row("edge_sclerp_extrapolate", [ref.sclerp(A0, A1, 1.5), ref.sclerp(A0, A1, -0.5)], "sclerp(a, b, 1.5), sclerp(a, b, -0.5)")
mT = -ref.dq_translation(np.array([0.0, 3.0, -4.0]))
spm = ref.screw_params(mT)
row("edge_minus_translation_screw", [spm[0], spm[1], spm[2], spm[3]], "to_screw(-translation(0,3,-4)): theta = 2pi")
Hpi = ref.dq_from_rt(ref.q_rotation(math.pi, np.array([0.0, 0.0, 1.0])), np.array([1.0, 0.0, 0.0]))
row("edge_sclerp_half_turn", [Hpi, ref.sclerp(DQ.identity(), Hpi, 0.5)],
    "relative rotation exactly pi: sclerp(identity, H, 0.5) (sign rule: scalar 0 is not < 0, no flip)")

print("// tests/acceptance/expected_values.hpp -- GENERATED by tests/acceptance/generate_expected.py")
print("// from the Python reference tests/reference/dualq_reference.py. Do not edit by hand:")
print("//   python3 tests/acceptance/generate_expected.py > tests/acceptance/expected_values.hpp")
print("// Layouts: see the docstring of generate_expected.py (mat4/mat8 row-major, multivectors")
print("// indexed by blade bitmask with bit i <-> e_i, points {weighted position, mass}).")
print("#pragma once")
print()
print("namespace acceptance::expected {")
print("\n".join(OUT))
print()
print("}  // namespace acceptance::expected")
