"""
dualq_reference.py -- an independent numpy model of the formulas dualq implements.

R. Goldman, *Dual Quaternions and Their Associated Clifford Algebras* (CRC Press, 2024).
Each formula's docstring cites the part of the book it belongs to: "Goldman §1.3.3" is Part I,
section 1.3.3; "Goldman II.2" is Part II, chapter 2 (followed by the topic).  Signs, storage and
orientations are the library's conventions (docs/conventions.md); where the book leaves a sign or
a normalization open, the docstring says which one is used here.

This file does not use the C++ library.  tests/acceptance/generate_expected.py imports it to
print tests/acceptance/expected_values.hpp; running it directly runs a few self-checks against
plain 4x4 matrices and across the three models:  python3 tests/reference/dualq_reference.py

Conventions
  quaternion       q = m O + v              np.array([m, v1, v2, v3]), O = the identity
  dual quaternion  q^ = q0 + q1 eps         DQ(q0, q1), eps^2 = 0
  mass-point       m O + eps p              the point p/m (m != 0), the vector p (m == 0)
  plane            N + eps d O              { x : N.x + d = 0 }
  line             v + eps m                Pluecker: direction v, moment m = p x v
  motions          points, vectors, planes  X -> q^ X q^dagger   (dagger = q0* - eps q1*)
                   lines                    L -> q^ L q^*        (*      = q0* + eps q1*)
  4x4 matrices act on column vectors (x, y, z, w); the book prints row-vector matrices, the
  transposes of these.
"""
from __future__ import annotations

import math

import numpy as np

TOL = 1e-12


# =============================================================================
# 3-vectors
# =============================================================================

def vec3(x):
    return np.asarray(x, dtype=float).reshape(3)


def unit(v):
    v = vec3(v)
    n = np.linalg.norm(v)
    if n < TOL:
        raise ValueError("cannot normalize a zero vector")
    return v / n


def skew(v):
    """[v]_x, the matrix with skew(v) @ w == v x w."""
    x, y, z = vec3(v)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def rodrigues(theta, u):
    """Goldman §1.2.1: the rotation v -> R v R* as a 3x3 matrix, I + sin(t)[u]x + (1 - cos(t))[u]x^2
    (angle theta in radians, right-hand rule, about the unit axis u)."""
    K = skew(unit(u))
    return np.eye(3) + math.sin(theta) * K + (1.0 - math.cos(theta)) * (K @ K)


# =============================================================================
# Goldman §1.2.1 quaternions  m O + v  ->  [m, v1, v2, v3]
# =============================================================================

def Q(m=0.0, v=(0.0, 0.0, 0.0)):
    """Goldman §1.2.1: the quaternion m O + v."""
    return np.array([float(m), *vec3(v)])


def qv(q):
    """Goldman §1.2.1: the vector part v of m O + v."""
    return np.asarray(q[1:4], dtype=float)


def qmul(p, q):
    """Goldman §1.2.1: (m O + u)(n O + v) = (m n - u.v) O + m v + n u + u x v (Hamilton)."""
    m, u = p[0], p[1:4]
    n, v = q[0], q[1:4]
    return np.concatenate([[m * n - u @ v], m * v + n * u + np.cross(u, v)])


def qconj(q):
    """Goldman §1.2.1: the conjugate (m O + v)* = m O - v."""
    return np.array([q[0], -q[1], -q[2], -q[3]])


def qdot(p, q):
    """Goldman §1.2.1: p.q = (p q* + q p*)/2 = m n + u.v."""
    return float(np.dot(p, q))


def qnorm2(q):
    """Goldman §1.2.1: |q|^2 = q q*."""
    return float(np.dot(q, q))


def qnorm(q):
    """Goldman §1.2.1: |q|."""
    return math.sqrt(qnorm2(q))


def qinv(q):
    """Goldman §1.2.1: q^-1 = q*/|q|^2 (q != 0)."""
    n2 = qnorm2(q)
    if n2 < TOL * TOL:
        raise ZeroDivisionError("a zero quaternion has no inverse")
    return qconj(q) / n2


def q_left_matrix(q):
    """Goldman §1.5.1: the 4x4 matrix L(q) with L(q) @ x == q x."""
    m, a, b, c = q
    return np.array([[m, -a, -b, -c], [a, m, -c, b], [b, c, m, -a], [c, -b, a, m]], dtype=float)


def q_right_matrix(q):
    """Goldman §1.5.1: the 4x4 matrix R(q) with R(q) @ x == x q."""
    m, a, b, c = q
    return np.array([[m, -a, -b, -c], [a, m, c, -b], [b, -c, m, a], [c, b, -a, m]], dtype=float)


def q_rotation(theta, u):
    """Goldman §1.2.1: R = cos(theta/2) O + sin(theta/2) u; v -> R v R* turns v by theta about u."""
    u = unit(u)
    return Q(math.cos(theta / 2), math.sin(theta / 2) * u)


def q_to_rotmatrix(q):
    """Goldman §1.9.2: the 3x3 matrix of v -> q v q* (q is normalized first)."""
    w, x, y, z = np.asarray(q, float) / qnorm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])


def rotmatrix_to_q(R):
    """Goldman §1.9.2: the unit quaternion of a rotation matrix by Shepperd's method (branch on
    the largest of trace, R00, R11, R22); the representative with scalar part >= 0."""
    R = np.asarray(R, float)
    tr = np.trace(R)
    k = int(np.argmax([tr, R[0, 0], R[1, 1], R[2, 2]]))
    if k == 0:
        w = 0.5 * math.sqrt(max(0.0, 1.0 + tr))
        f = 0.25 / w
        q = np.array([w, (R[2, 1] - R[1, 2]) * f, (R[0, 2] - R[2, 0]) * f, (R[1, 0] - R[0, 1]) * f])
    elif k == 1:
        x = 0.5 * math.sqrt(max(0.0, 1.0 + R[0, 0] - R[1, 1] - R[2, 2]))
        f = 0.25 / x
        q = np.array([(R[2, 1] - R[1, 2]) * f, x, (R[0, 1] + R[1, 0]) * f, (R[0, 2] + R[2, 0]) * f])
    elif k == 2:
        y = 0.5 * math.sqrt(max(0.0, 1.0 - R[0, 0] + R[1, 1] - R[2, 2]))
        f = 0.25 / y
        q = np.array([(R[0, 2] - R[2, 0]) * f, (R[0, 1] + R[1, 0]) * f, y, (R[1, 2] + R[2, 1]) * f])
    else:
        z = 0.5 * math.sqrt(max(0.0, 1.0 - R[0, 0] - R[1, 1] + R[2, 2]))
        f = 0.25 / z
        q = np.array([(R[1, 0] - R[0, 1]) * f, (R[0, 2] + R[2, 0]) * f, (R[1, 2] + R[2, 1]) * f, z])
    if q[0] < 0:
        q = -q
    return q / qnorm(q)


def q_exp(q):
    """Goldman §1.6.2: exp(m O + v) = e^m (cos|v| O + sin|v| v/|v|)."""
    m, v = q[0], q[1:4]
    a = np.linalg.norm(v)
    s = math.sin(a) / a if a > 1e-12 else 1.0 - a * a / 6.0
    return math.exp(m) * np.concatenate([[math.cos(a)], s * v])


def q_log(q):
    """Goldman §1.6.2: the principal log, log|q| O + atan2(|v|, m) v/|v|."""
    m, v = q[0], q[1:4]
    a = np.linalg.norm(v)
    phi = math.atan2(a, m)
    s = phi / a if a > 1e-12 else 1.0 / m if abs(m) > 0 else 0.0
    return np.concatenate([[math.log(qnorm(q))], s * v])


def q_pow(q, t):
    """Goldman §1.6.2: q^t = exp(t log q)."""
    return q_exp(t * q_log(q))


def slerp(p, q, t):
    """Goldman §1.6.1: slerp(p, q; t) = sin((1-t)phi)/sin(phi) p + sin(t phi)/sin(phi) q with
    cos(phi) = p.q; q is replaced by -q when p.q < 0 (shortest path), and nearly equal ends
    (phi < 1e-9) use the normalized linear interpolation."""
    p = np.asarray(p, float)
    q = np.asarray(q, float)
    c = qdot(p, q)
    if c < 0:
        q, c = -q, -c
    phi = math.acos(min(1.0, c))
    if phi < 1e-9:
        r = (1 - t) * p + t * q
        return r / qnorm(r)
    s = math.sin(phi)
    return (math.sin((1 - t) * phi) / s) * p + (math.sin(t * phi) / s) * q


# =============================================================================
# Goldman §1.1 dual numbers  a + b eps;  f(a + b eps) = f(a) + b f'(a) eps
# =============================================================================

class Dual:
    """Goldman §1.1: the dual number a + b eps, eps != 0, eps^2 = 0."""
    __slots__ = ("a", "b")

    def __init__(self, a=0.0, b=0.0):
        self.a = float(a)
        self.b = float(b)

    @staticmethod
    def lift(x):
        return x if isinstance(x, Dual) else Dual(x, 0.0)

    def __add__(self, o):
        o = Dual.lift(o)
        return Dual(self.a + o.a, self.b + o.b)

    __radd__ = __add__

    def __sub__(self, o):
        o = Dual.lift(o)
        return Dual(self.a - o.a, self.b - o.b)

    def __neg__(self):
        return Dual(-self.a, -self.b)

    def __mul__(self, o):
        """Goldman §1.1: (a + b eps)(x + y eps) = a x + (a y + b x) eps; dual numbers are central,
        so a dual number times a dual quaternion scales both parts."""
        if isinstance(o, DQ):
            return o * self
        o = Dual.lift(o)
        return Dual(self.a * o.a, self.a * o.b + self.b * o.a)

    __rmul__ = __mul__

    def inverse(self):
        """Goldman §1.1: 1/(a + b eps) = 1/a - (b/a^2) eps, defined iff a != 0."""
        if abs(self.a) < TOL:
            raise ZeroDivisionError("a dual number with zero real part has no inverse")
        return Dual(1.0 / self.a, -self.b / (self.a * self.a))

    def __truediv__(self, o):
        return self * Dual.lift(o).inverse()

    def __pow__(self, n):
        """Goldman §1.1: (a + b eps)^n = a^n + n a^(n-1) b eps (real n; a > 0 unless n is an integer)."""
        return Dual(self.a ** n, n * self.a ** (n - 1) * self.b)

    def __repr__(self):
        return f"Dual({self.a!r}, {self.b!r})"


def dsqrt(x):
    """Goldman §1.1: sqrt(a + b eps) = sqrt(a) + b/(2 sqrt(a)) eps (a > 0)."""
    if x.a <= 0:
        raise ValueError("dual sqrt needs a positive real part")
    r = math.sqrt(x.a)
    return Dual(r, x.b / (2 * r))


def dsin(x):
    """Goldman §1.1: sin(a + b eps) = sin(a) + b cos(a) eps."""
    return Dual(math.sin(x.a), x.b * math.cos(x.a))


def dcos(x):
    """Goldman §1.1: cos(a + b eps) = cos(a) - b sin(a) eps."""
    return Dual(math.cos(x.a), -x.b * math.sin(x.a))


def dtan(x):
    """Goldman §1.1: tan(a + b eps) = tan(a) + b/cos^2(a) eps."""
    c = math.cos(x.a)
    return Dual(math.tan(x.a), x.b / (c * c))


def dexp(x):
    """Goldman §1.1: exp(a + b eps) = e^a + b e^a eps."""
    e = math.exp(x.a)
    return Dual(e, x.b * e)


def dlog(x):
    """Goldman §1.1: log(a + b eps) = log(a) + (b/a) eps (a > 0)."""
    if x.a <= 0:
        raise ValueError("dual log needs a positive real part")
    return Dual(math.log(x.a), x.b / x.a)


def datan2(y, x):
    """Goldman §1.1: atan2(y0 + y1 eps, x0 + x1 eps) = atan2(y0, x0) + (x0 y1 - y0 x1)/(x0^2 + y0^2) eps."""
    r2 = x.a * x.a + y.a * y.a
    if r2 < TOL * TOL:
        raise ValueError("dual atan2 is undefined at the origin")
    return Dual(math.atan2(y.a, x.a), (x.a * y.b - y.a * x.b) / r2)


def dacos(x):
    """Goldman §1.1: acos(a + b eps) = acos(a) - b/sqrt(1 - a^2) eps (|a| < 1)."""
    if abs(x.a) >= 1:
        raise ValueError("dual acos needs |real part| < 1")
    return Dual(math.acos(x.a), -x.b / math.sqrt(1 - x.a * x.a))


def dpow(x, y):
    """Goldman §1.1: x^y = exp(y log x) for dual x (real part > 0) and dual y."""
    return dexp(Dual.lift(y) * dlog(x))


# =============================================================================
# Goldman §1.2 dual quaternions  q^ = q0 + q1 eps
# =============================================================================

class DQ:
    """Goldman §1.1, §1.2: the dual quaternion q0 + q1 eps (q0, q1 quaternion arrays)."""
    __slots__ = ("q0", "q1")

    def __init__(self, q0=None, q1=None):
        self.q0 = np.zeros(4) if q0 is None else np.asarray(q0, dtype=float).reshape(4).copy()
        self.q1 = np.zeros(4) if q1 is None else np.asarray(q1, dtype=float).reshape(4).copy()

    def as8(self):
        """the 8 coordinates (q0 | q1)"""
        return np.concatenate([self.q0, self.q1])

    @staticmethod
    def identity():
        return DQ(Q(1.0), Q(0.0))

    def __add__(self, o):
        return DQ(self.q0 + o.q0, self.q1 + o.q1)

    def __sub__(self, o):
        return DQ(self.q0 - o.q0, self.q1 - o.q1)

    def __neg__(self):
        return DQ(-self.q0, -self.q1)

    def __mul__(self, o):
        """Goldman §1.1 eq. (1.1): (p0 + p1 eps)(q0 + q1 eps) = p0 q0 + (p0 q1 + p1 q0) eps;
        also the product with a dual number or a real number."""
        if isinstance(o, DQ):
            return DQ(qmul(self.q0, o.q0), qmul(self.q0, o.q1) + qmul(self.q1, o.q0))
        if isinstance(o, Dual):
            return DQ(o.a * self.q0, o.a * self.q1 + o.b * self.q0)
        return DQ(self.q0 * float(o), self.q1 * float(o))

    __rmul__ = __mul__          # only ever called with a real or a dual number, both central

    def conj(self):
        """Goldman §1.2.2: the quaternion conjugate q^* = q0* + q1* eps (an anti-automorphism)."""
        return DQ(qconj(self.q0), qconj(self.q1))

    def dconj(self):
        """Goldman §1.2.2: the dual conjugate q^bar = q0 - q1 eps (an automorphism)."""
        return DQ(self.q0, -self.q1)

    def cconj(self):
        """Goldman §1.2.2: the combined conjugate q^dagger = q0* - q1* eps (an anti-automorphism)."""
        return DQ(qconj(self.q0), -qconj(self.q1))

    def dot(self, o):
        """Goldman §1.2.3: p^.q^ = (p^ q^* + q^ p^*)/2 = p0.q0 + (p0.q1 + p1.q0) eps, a dual number."""
        return Dual(qdot(self.q0, o.q0), qdot(self.q0, o.q1) + qdot(self.q1, o.q0))

    def norm2(self):
        """Goldman §1.2.3: |q^|^2 = q^ q^* = |q0|^2 + 2 (q0.q1) eps."""
        return self.dot(self)

    def norm(self):
        """Goldman §1.2.3: |q^| = |q0| + (q0.q1)/|q0| eps (q0 != 0)."""
        return dsqrt(self.norm2())

    def inverse(self):
        """Goldman §1.2.3: q^-1 = q0^-1 - q0^-1 q1 q0^-1 eps, which exists iff q0 != 0."""
        if qnorm(self.q0) < TOL:
            raise ZeroDivisionError("a dual quaternion with zero real part has no inverse")
        i0 = qinv(self.q0)
        return DQ(i0, -qmul(qmul(i0, self.q1), i0))

    def normalized(self):
        """Goldman §1.5.2: renormalization q^/|q^| = q0/|q0| + (q1/|q0| - q0 (q0.q1)/|q0|^3) eps."""
        n = qnorm(self.q0)
        if n < TOL:
            raise ZeroDivisionError("cannot renormalize: the real part is zero")
        return DQ(self.q0 / n, self.q1 / n - self.q0 * qdot(self.q0, self.q1) / n ** 3)

    def __repr__(self):
        return f"DQ({self.q0}, {self.q1})"


ONE = DQ.identity()


# =============================================================================
# Goldman §1.3 points, vectors, planes, lines
# =============================================================================

def dq_point(p, m=1.0):
    """Goldman §1.3.1: the mass-point m O + eps p (the point p/m; m = 1 gives the point p)."""
    return DQ(Q(m), Q(0.0, p))


def dq_vector(v):
    """Goldman §1.3.1: the vector eps v (mass 0, a point at infinity)."""
    return DQ(Q(0.0), Q(0.0, v))


def dq_plane(N, d):
    """Goldman §1.3.2: the plane N.x + d = 0 as N + eps d O (the sign of d is this library's choice)."""
    return DQ(Q(0.0, N), Q(d))


def dq_line(v, m):
    """Goldman §1.3.3: the line v + eps m in Pluecker coordinates (m = p x v for p on the line)."""
    return DQ(Q(0.0, v), Q(0.0, m))


def dq_line_two_points(p, q):
    """Goldman §1.3.3: the line through p then q, v = q - p, m = p x q."""
    p, q = vec3(p), vec3(q)
    return dq_line(q - p, np.cross(p, q))


def point_coords(X):
    """Goldman §1.3.1: the affine point p/m of a mass-point m O + eps p (m != 0)."""
    m = float(X.q0[0])
    if abs(m) < TOL:
        raise ZeroDivisionError("mass 0: a vector, not a point")
    return qv(X.q1) / m


def plane_coords(X):
    """Goldman §1.3.2: (N, d) of the plane N + eps d."""
    return qv(X.q0), float(X.q1[0])


def line_coords(X):
    """Goldman §1.3.3: (v, m) of the line v + eps m."""
    return qv(X.q0), qv(X.q1)


def plane_point_signed_dist(Pi, X):
    """Goldman §1.3.2: P.Pi = (N.p + d) eps for P = O + eps p, so the signed distance is
    (N.p + d)/|N| (a mass-point is divided by its mass)."""
    N, _ = plane_coords(Pi)
    return X.dot(Pi).b / np.linalg.norm(N) / float(X.q0[0])


def plane_three_points(p, q, r):
    """Goldman §1.3.2: the plane through p, q, r: N = (q - p) x (r - p), d = -N.p."""
    p, q, r = vec3(p), vec3(q), vec3(r)
    N = np.cross(q - p, r - p)
    return dq_plane(N, -float(N @ p))


def plane_line_point(L, p):
    """Goldman §1.3.3: the plane through the line (v, m) and the point p: N = m + v x p, d = -m.p."""
    v, m = line_coords(L)
    p = vec3(p)
    return dq_plane(m + np.cross(v, p), -float(m @ p))


def dist_point_line(L, p):
    """Goldman §1.3.3: the distance |p x v - m|/|v| from p to the line (v, m)."""
    v, m = line_coords(L)
    return float(np.linalg.norm(np.cross(vec3(p), v) - m) / np.linalg.norm(v))


def normalize_line(L):
    """Goldman §1.3.3: the unit line L/|v| (|v| = 0, a line at infinity, is rejected)."""
    v, m = line_coords(L)
    n = np.linalg.norm(v)
    if n < TOL:
        raise ZeroDivisionError("a line at infinity cannot be normalized")
    return dq_line(v / n, m / n)


def reciprocal_product(L1, L2):
    """Goldman §1.3.3: v1.m2 + v2.m1, the eps part of L1.L2; zero iff the lines are coplanar."""
    v1, m1 = line_coords(L1)
    v2, m2 = line_coords(L2)
    return float(v1 @ m2 + v2 @ m1)


def dist_lines(L1, L2):
    """Goldman §1.3.3: the distance |v1.m2 + v2.m1|/|v1 x v2| between two lines; for parallel
    lines the distance from L1 to the point of L2 closest to the origin, v2 x m2/|v2|^2."""
    v1, _ = line_coords(L1)
    v2, m2 = line_coords(L2)
    c = np.cross(v1, v2)
    if np.linalg.norm(c) > 1e-12:
        return abs(reciprocal_product(L1, L2)) / np.linalg.norm(c)
    return dist_point_line(L1, np.cross(v2, m2) / (v2 @ v2))


def line_dual_angle(L1, L2):
    """Goldman §1.3.3: for unit lines L1.L2 = cos(theta + eps d) = cos(theta) - d sin(theta) eps.
    Returns (theta, d): theta in [0, pi] is the angle of v1 and v2, read with atan2 from the
    dual cosine and |v1 x v2| (the real vector part of (L1 L2 - L2 L1)/2); d is the signed
    distance from L1 to L2 along v1 x v2.  Parallel lines are rejected."""
    A, B = normalize_line(L1), normalize_line(L2)
    c = A.dot(B)
    C = (A * B - B * A) * 0.5
    s = np.linalg.norm(qv(C.q0))
    if s < 1e-12:
        raise ValueError("parallel lines: the dual angle is undefined")
    return math.atan2(s, c.a), -c.b / s


def line_two_planes(P1, P2):
    """Goldman §1.3.3 (dual Pluecker coordinates): the line where two planes meet,
    (Pi1 Pi2bar - Pi2 Pi1bar)/2 = (N1 x N2) + eps (d1 N2 - d2 N1); parallel planes give a line
    at infinity (v = 0)."""
    return (P1 * P2.dconj() - P2 * P1.dconj()) * 0.5


def meet_line_plane(L, Pi):
    """Goldman §1.3.3: the mass-point (N.v) O + eps (N x m - d v) where the line (v, m) meets the
    plane (N, d): mass 0 if the line is parallel to the plane, all zero if it lies in it."""
    v, m = line_coords(L)
    N, d = plane_coords(Pi)
    return dq_point(np.cross(N, m) - d * v, m=float(N @ v))


def meet_three_planes(P1, P2, P3):
    """Goldman §1.3.3: the mass-point common to three planes: mass det[N1 N2 N3], position
    -(d1 N2 x N3 + d2 N3 x N1 + d3 N1 x N2)."""
    (N1, d1), (N2, d2), (N3, d3) = plane_coords(P1), plane_coords(P2), plane_coords(P3)
    mass = float(N1 @ np.cross(N2, N3))
    pos = -(d1 * np.cross(N2, N3) + d2 * np.cross(N3, N1) + d3 * np.cross(N1, N2))
    return dq_point(pos, m=mass)


def D(X):
    """Goldman §1.3.4: duality D(q0 + q1 eps) = q1 + q0 eps, a linear involution (not
    multiplicative): the point O + eps p <-> the plane p.x + 1 = 0, the line (v, m) <-> (m, v)."""
    return DQ(X.q1, X.q0)


# =============================================================================
# Goldman §1.4 rigid motions
# =============================================================================

def dq_translation(t):
    """Goldman §1.4.1: the translation by t, T = O + eps t/2."""
    return DQ(Q(1.0), Q(0.0, 0.5 * vec3(t)))


def dq_rotation(theta, u):
    """Goldman §1.4.1: the rotation by theta about the axis u through the origin,
    cos(theta/2) O + sin(theta/2) u."""
    return DQ(q_rotation(theta, u), Q(0.0))


def dq_from_rt(qrot, t):
    """Goldman §1.4.1: x -> R x + t (rotate first, then translate) is T_t R = R + eps (t/2) R."""
    return DQ(qrot, 0.5 * qmul(Q(0.0, t), qrot))


def dq_from_screw(theta, d, u, m):
    """Goldman §1.4.3: the screw cos(theta^/2) + sin(theta^/2) L^ with the dual angle
    theta^ = theta + eps d and the unit axis L^ = u + eps m."""
    th = Dual(theta, d)
    return ONE * dcos(th * 0.5) + dq_line(u, m) * dsin(th * 0.5)


def dq_screw(theta, d, u, a):
    """Goldman §1.4.3: the screw about the axis through a with direction u: rotation by theta and
    translation by d along u (they commute), i.e. dq_from_screw with m = a x u."""
    u = unit(u)
    return dq_from_screw(theta, d, u, np.cross(vec3(a), u))


def dq_rotation_about_line(theta, u, a):
    """Goldman §1.4.2: the rotation by theta about the line through a with direction u,
    T_a R T_a^* = cos(theta/2) + sin(theta/2) (u + eps a x u), the screw with d = 0."""
    return dq_screw(theta, 0.0, u, a)


def act_point(q, X):
    """Goldman §1.4.1: a point, vector, mass-point or plane moves by X -> q X q^dagger
    (Goldman §1.4.4 for planes)."""
    return q * X * q.cconj()


def act_line(q, L):
    """Goldman §1.4.5: a line moves by L -> q L q^* (q must be unit)."""
    return q * L * q.conj()


def dq_translation_vector(q):
    """Goldman §1.4.1: the translation t = 2 vec(q1 q0^*) of a unit q^ = T_t R."""
    return qv(2.0 * qmul(q.q1, qconj(q.q0)))


def screw_params(q, tol=1e-9):
    """Goldman §1.4.3 (Chasles): (theta, d, u, m) of a unit q^ = cos(theta^/2) + sin(theta^/2)(u + eps m).
    With q0 = (s, w) and t = 2 vec(q1 q0^*): theta = 2 atan2(|w|, s) in [0, 2 pi), u = w/|w|,
    d = u.t (stable for every theta), m = (vec q1 - (d/2) cos(theta/2) u)/sin(theta/2).
    A pure translation (w = 0) gives theta = 0 (2 pi for q0 = -O), u = t/|t|, d = |t|, m = 0
    (the axis through the origin); the identity gives u = (0, 0, 1), d = 0."""
    s, w = q.q0[0], q.q0[1:4]
    sw = np.linalg.norm(w)
    t = dq_translation_vector(q)
    if sw > tol:
        theta = 2.0 * math.atan2(sw, s)
        u = w / sw
        d = float(u @ t)
        m = (q.q1[1:4] - 0.5 * d * math.cos(theta / 2) * u) / math.sin(theta / 2)
        return theta, d, u, m
    theta = 0.0 if s > 0 else 2.0 * math.pi
    nt = np.linalg.norm(t)
    if nt < tol:
        return theta, 0.0, np.array([0.0, 0.0, 1.0]), np.zeros(3)
    return theta, nt, t / nt, np.zeros(3)


def reflect_point(Pi, X):
    """Goldman §1.4.6: the mirror image of a point, mass-point or vector X in the unit plane Pi,
    X -> -Pi X^* Pi (mass kept).  Of the equivalent sign/conjugate forms this is the one used here."""
    return -(Pi * X.conj() * Pi)


def reflect_plane(Pi, X):
    """Goldman §1.4.6: the mirror image of a plane X in the unit plane Pi, X -> -Pi X^* Pi
    (the normal goes to the mirrored normal)."""
    return -(Pi * X.conj() * Pi)


def reflect_line(Pi, L):
    """Goldman §1.4.6: the mirror image of a line in the unit plane Pi, L -> Pi Lbar Pibar
    (the direction goes to the mirrored direction)."""
    return Pi * L.dconj() * Pi.dconj()


def two_reflections_dq(Pi1, Pi2):
    """Goldman §1.4.6: reflecting in Pi1, then in Pi2, is the rigid motion q^ = Pi2 Pi1^* (acting by
    q^ X q^dagger): a rotation about their common line by twice the dihedral angle, or for
    parallel planes (N, d1), (N, d2) the translation by 2 (d1 - d2) N."""
    return Pi2 * Pi1.conj()


def orth_project_point(Pi, X):
    """Goldman §1.4.6: the orthogonal projection of a mass-point onto the unit plane Pi,
    (X + reflect(X))/2 = (X - Pi X^* Pi)/2, linear on mass-points."""
    return (X + reflect_point(Pi, X)) * 0.5


# =============================================================================
# Goldman §1.5 rigid motions as rotations in 8 dimensions
# =============================================================================

def dq_left8(q):
    """Goldman §1.5.1: the 8x8 matrix of x^ -> q^ x^ on (x0 | x1): [[L(q0), 0], [L(q1), L(q0)]].
    For a rotation it has four invariant planes, for a translation it is a shear (Goldman §1.8)."""
    L0, L1 = q_left_matrix(q.q0), q_left_matrix(q.q1)
    return np.block([[L0, np.zeros((4, 4))], [L1, L0]])


def dq_right8(q):
    """Goldman §1.5.1: the 8x8 matrix of x^ -> x^ q^: [[R(q0), 0], [R(q1), R(q0)]]."""
    R0, R1 = q_right_matrix(q.q0), q_right_matrix(q.q1)
    return np.block([[R0, np.zeros((4, 4))], [R1, R0]])


def dq_sandwich8_point(q):
    """Goldman §1.5.1: the 8x8 matrix of X -> q^ X q^dagger, L8(q^) R8(q^dagger)."""
    return dq_left8(q) @ dq_right8(q.cconj())


def dq_sandwich8_line(q):
    """Goldman §1.5.1: the 8x8 matrix of L -> q^ L q^*, L8(q^) R8(q^*)."""
    return dq_left8(q) @ dq_right8(q.conj())


# =============================================================================
# Goldman §1.6 screw linear interpolation
# =============================================================================

def dq_log(q):
    """Goldman §1.6.2: log q^ = (theta^/2) L^ = (theta/2) u + eps ((d/2) u + (theta/2) m) for a unit q^,
    with (theta, d, u, m) from screw_params (no sign flip: q0 with a negative scalar part keeps
    theta > pi); a pure translation gives eps t/2; -(translation) is rejected."""
    theta, d, u, m = screw_params(q)
    if abs(theta - 2 * math.pi) < 1e-12 and np.linalg.norm(q.q0[1:]) < 1e-9:
        raise ValueError("log of -(translation) is undefined; negate the dual quaternion first")
    return DQ(Q(0.0, 0.5 * theta * u), Q(0.0, 0.5 * d * u + 0.5 * theta * m))


def dq_exp(xi):
    """Goldman §1.6.2: exp of a pure xi = a + eps b: for a != 0 the screw with theta/2 = |a|,
    u = a/|a|, d/2 = b.u, m = (b - (b.u) u)/|a|; for a = 0 exactly O + eps b."""
    a, b = qv(xi.q0), qv(xi.q1)
    na = np.linalg.norm(a)
    if na < 1e-12:
        return DQ(Q(1.0), Q(0.0, b))
    u = a / na
    half_d = float(b @ u)
    return dq_from_screw(2 * na, 2 * half_d, u, (b - half_d * u) / na)


def dq_pow(q, t):
    """Goldman §1.6.2: q^t = cos(t theta^/2) + sin(t theta^/2) L^ = exp(t log q^) for a unit q^;
    a pure translation gives (O + eps s/2)^t = O + eps t s/2; -(translation) is rejected."""
    if np.linalg.norm(q.q0[1:]) < 1e-9:
        if q.q0[0] < 0:
            raise ValueError("pow of -(translation) is ambiguous; negate first")
        return DQ(Q(1.0), t * q.q1)
    theta, d, u, m = screw_params(q)
    return dq_from_screw(t * theta, t * d, u, m)


def sclerp(qa, qb, t):
    """Goldman §1.6.3: ScLERP(qa, qb; t) = qa (qa^* qb)^t, with qb replaced by -qb when the scalar part
    of the real part of qa^* qb is negative (shortest path; at exactly 0 no flip)."""
    delta = qa.conj() * qb
    if delta.q0[0] < 0:
        delta = -delta
    return qa * dq_pow(delta, t)


def dlb(weights, dqs):
    """Goldman §1.6.3 with §1.5.2: dual quaternion linear blending (Kavan et al.),
    normalize(sum w_i q_i) after flipping each q_i whose real part has a negative dot product
    with that of q_0."""
    acc = DQ()
    for w, q in zip(weights, dqs):
        if qdot(q.q0, dqs[0].q0) < 0:
            q = -q
        acc = acc + q * w
    return acc.normalized()


# =============================================================================
# Goldman §1.7 perspective and pseudo-perspective
# eye E; perspective plane S through Q with unit normal N; h = (E - Q).N; foot F = E - h N
# =============================================================================

def quat_persp_q(theta, N):
    """Goldman §1.7.1: q = cos(theta/2) O + sin(theta/2) N.  The sandwich x -> q x q (q on both sides)
    turns the O-N plane by theta, (mass m, height z = x.N) -> (m cos - z sin, m sin + z cos),
    converting distance along N into mass, and fixes the vectors orthogonal to N."""
    return Q(math.cos(theta / 2), math.sin(theta / 2) * unit(N))


def quat_persp_matrix(theta, N):
    """Goldman §1.7.1: the orthogonal 4x4 matrix of x -> q x q on (p; m):
    [[I + (cos - 1) N N^T, sin N], [-sin N^T, cos]]."""
    N = unit(N)
    c, s = math.cos(theta), math.sin(theta)
    M = np.eye(4)
    M[:3, :3] = np.eye(3) + (c - 1.0) * np.outer(N, N)
    M[:3, 3] = s * N
    M[3, :3] = -s * N
    M[3, 3] = c
    return M


def quat_perspective(E, Qp, N, p, theta=math.pi / 2):
    """Goldman §1.7.1: perspective by a quaternion sandwich.  For theta in (0, pi), projecting
    q (O + p) q orthogonally onto S_theta: N.x = -tan(theta/2) is the perspective from
    E_theta = cot(theta) N onto S_theta; a general eye and plane (h > 0) are first moved there by
    the similarity sigma(x) = cot(theta) N + (csc(theta)/h)(x - E).  (The placement of E_theta and
    S_theta is this library's normalization.)"""
    E, Qp, N, p = vec3(E), vec3(Qp), unit(N), vec3(p)
    h = float((E - Qp) @ N)
    if h <= TOL:
        raise ValueError("need (E - Q).N > 0: the eye strictly on the +N side of the plane")
    lam = (1.0 / math.sin(theta)) / h
    c0 = (math.cos(theta) / math.sin(theta)) * N
    qq = quat_persp_q(theta, N)
    y = qmul(qmul(qq, Q(1.0, c0 + lam * (p - E))), qq)
    pos = qv(y) / y[0]
    img = pos - (pos @ N) * N - math.tan(theta / 2) * N
    return E + (img - c0) / lam


def dq_dual_translate(t, X):
    """Goldman §1.7.2: D o T_t o D, the shear m O + eps p -> (m - t.p) O + eps p that converts
    distance along t into mass (duality does not commute with translations)."""
    return D(act_point(dq_translation(t), D(X)))


def _persp_setup(E, Qp, N):
    E, Qp, N = vec3(E), vec3(Qp), unit(N)
    h = float((E - Qp) @ N)
    if abs(h) < TOL:
        raise ValueError("the eye lies on the perspective plane")
    return E, Qp, N, h, E - h * N


def dq_pseudo_perspective(E, Qp, N, X):
    """Goldman §1.7.4: pseudo-perspective T_F o (D o T_{N/h} o D) o T_{-F} on mass-points: it fixes S
    pointwise, sends E to infinity (direction N) and keeps depth order; equals M_pseudo/h."""
    E, Qp, N, h, F = _persp_setup(E, Qp, N)
    Y = act_point(dq_translation(-F), X)
    Y = dq_dual_translate(N / h, Y)
    return act_point(dq_translation(F), Y)


def dq_perspective(E, Qp, N, X):
    """Goldman §1.7.3: perspective = orthogonal projection onto S after the pseudo-perspective,
    (Y - S Y^* S)/2 with Y = pseudo(X), S = N + eps(-N.Q); equals M_persp/h.  A point on the plane
    through E parallel to S gets mass 0; E itself gives the zero mass-point."""
    E, Qp, N, h, F = _persp_setup(E, Qp, N)
    return orth_project_point(dq_plane(N, -float(N @ Qp)), dq_pseudo_perspective(E, Qp, N, X))


def mat_perspective(E, Qp, N):
    """Goldman §1.7.3: the (singular) perspective matrix on columns (p; m),
    [[h I - E N^T, (N.Q) E], [-N^T, N.E]]."""
    E, Qp, N = vec3(E), vec3(Qp), unit(N)
    h = float((E - Qp) @ N)
    M = np.zeros((4, 4))
    M[:3, :3] = h * np.eye(3) - np.outer(E, N)
    M[:3, 3] = float(N @ Qp) * E
    M[3, :3] = -N
    M[3, 3] = float(N @ E)
    return M


def mat_pseudo_perspective(E, Qp, N):
    """Goldman §1.7.4: the (nonsingular) pseudo-perspective matrix, E replaced by the foot F in the
    upper blocks: [[h I - F N^T, (N.Q) F], [-N^T, N.E]] (the depth normalization of the dual
    quaternion construction)."""
    E, Qp, N = vec3(E), vec3(Qp), unit(N)
    h = float((E - Qp) @ N)
    F = E - h * N
    M = np.zeros((4, 4))
    M[:3, :3] = h * np.eye(3) - np.outer(F, N)
    M[:3, 3] = float(N @ Qp) * F
    M[3, :3] = -N
    M[3, 3] = float(N @ E)
    return M


# =============================================================================
# Goldman §1.9 matrices versus dual quaternions
# =============================================================================

def dq_to_mat4(q):
    """Goldman §1.9.2: a unit q^ as [[R, t], [0, 1]], R = rot(q0), t = 2 vec(q1 q0^*)."""
    M = np.eye(4)
    M[:3, :3] = q_to_rotmatrix(q.q0)
    M[:3, 3] = dq_translation_vector(q)
    return M


def mat4_to_dq(M):
    """Goldman §1.9.2: [[R, t], [0, 1]] -> q0 = Shepperd(R) (scalar part >= 0), q1 = (1/2) t q0."""
    M = np.asarray(M, float)
    q0 = rotmatrix_to_q(M[:3, :3])
    return DQ(q0, 0.5 * qmul(Q(0.0, M[:3, 3]), q0))


# =============================================================================
# Goldman Part II: Clifford algebras.  One engine: basis vectors e0..e3 (e_i^2 = metric[i]),
# a multivector is a dict {blade bitmask: coefficient} with bit i <-> e_i.  The point model's
# coefficients are Laurent polynomials in the infinitesimal eps.
# =============================================================================

class Laurent:
    """Goldman II.3 (point model): a Laurent polynomial in the infinitesimal eps, {exponent: coefficient}."""
    __slots__ = ("c",)

    def __init__(self, c=None):
        self.c = {int(k): float(v) for k, v in (c or {}).items() if v != 0.0}

    @staticmethod
    def lift(x):
        return x if isinstance(x, Laurent) else Laurent({0: float(x)})

    def __add__(self, o):
        r = dict(self.c)
        for k, v in Laurent.lift(o).c.items():
            r[k] = r.get(k, 0.0) + v
        return Laurent(r)

    def __neg__(self):
        return Laurent({k: -v for k, v in self.c.items()})

    def __mul__(self, o):
        o, r = Laurent.lift(o), {}
        for k1, v1 in self.c.items():
            for k2, v2 in o.c.items():
                r[k1 + k2] = r.get(k1 + k2, 0.0) + v1 * v2
        return Laurent(r)

    __rmul__ = __mul__

    def iszero(self):
        return not self.c

    def std(self, tol=1e-9):
        """Goldman II.3: the standard part (eps -> 0); a surviving negative power is an infinite
        quantity and an error."""
        for k, v in self.c.items():
            if k < 0 and abs(v) > tol:
                raise ArithmeticError(f"infinite quantity: eps^{k} coefficient {v}")
        return self.c.get(0, 0.0)

    def coef(self, k):
        return self.c.get(k, 0.0)


def blade(name):
    """bitmask of a basis blade: blade("1") = 0, blade("e023") = 0b1101"""
    return sum(1 << int(i) for i in name[1:]) if name != "1" else 0


def _grade(k):
    return bin(k).count("1")


def _reorder_sign(a, b):
    """Goldman II.1: the sign of e_a e_b = +-e_(a xor b) from the anticommutations e_i e_j = -e_j e_i."""
    a >>= 1
    s = 0
    while a:
        s += _grade(a & b)
        a >>= 1
    return -1.0 if s & 1 else 1.0


class Algebra:
    """Goldman II.1: the Clifford algebra with e_i^2 = metric[i] (a float, or a Laurent for the
    point model's e0^2 = 1/eps)."""

    def __init__(self, metric):
        self.metric = list(metric)
        self.laurent = any(isinstance(m, Laurent) for m in metric)
        self.full = (1 << len(metric)) - 1

    def coerce(self, x):
        return Laurent.lift(x) if self.laurent else float(x)

    def zero(self):
        return Laurent() if self.laurent else 0.0

    def mv(self, d):
        return MV(self, {k: self.coerce(v) for k, v in d.items()})

    def scalar(self, x):
        return self.mv({0: x})

    def vector(self, coeffs):
        return self.mv({1 << i: c for i, c in enumerate(coeffs)})

    def pseudoscalar(self):
        return self.mv({self.full: 1.0})

    def blade_product(self, a, b):
        """e_a e_b = f e_(a xor b): f = reordering sign times the squares of the shared e_i."""
        f = self.coerce(_reorder_sign(a, b))
        common, i = a & b, 0
        while common:
            if common & 1:
                f = f * self.metric[i]
            common >>= 1
            i += 1
        return a ^ b, f


def _iszero(x):
    return x.iszero() if isinstance(x, Laurent) else x == 0.0


class MV:
    """Goldman II.1: a multivector, {blade bitmask: coefficient}."""
    __slots__ = ("alg", "d")

    def __init__(self, alg, d):
        self.alg = alg
        self.d = {k: v for k, v in d.items() if not _iszero(v)}

    def __add__(self, o):
        r = dict(self.d)
        for k, v in o.d.items():
            r[k] = r.get(k, self.alg.zero()) + v
        return MV(self.alg, r)

    def __neg__(self):
        return MV(self.alg, {k: -v for k, v in self.d.items()})

    def __sub__(self, o):
        return self + (-o)

    def scale(self, s):
        s = s if isinstance(s, Laurent) else self.alg.coerce(s)
        return MV(self.alg, {k: v * s for k, v in self.d.items()})

    def _prod(self, o, keep):
        alg, r = self.alg, {}
        for a, va in self.d.items():
            for b, vb in o.d.items():
                if not keep(a, b):
                    continue
                k, f = alg.blade_product(a, b)
                if _iszero(f):
                    continue
                r[k] = r.get(k, alg.zero()) + f * va * vb
        return MV(alg, r)

    def __mul__(self, o):
        """Goldman II.1: the geometric (Clifford) product (or scaling by a number)."""
        if not isinstance(o, MV):
            return self.scale(o)
        return self._prod(o, lambda a, b: True)

    def __xor__(self, o):
        """Goldman II.1: the outer product A ^ B = <A_r B_s>_(r+s)."""
        return self._prod(o, lambda a, b: (a & b) == 0)

    def dot(self, o):
        """Goldman II.1: the (Hestenes) inner product <A_r B_s>_|r-s|, r, s > 0."""
        return self._prod(o, lambda a, b: _grade(a) > 0 and _grade(b) > 0
                          and _grade(a ^ b) == abs(_grade(a) - _grade(b)))

    def reverse(self):
        """Goldman II.1: the reverse, sign (-1)^(k(k-1)/2) on grade k (the image of the
        quaternion conjugate)."""
        return MV(self.alg, {k: v if (_grade(k) * (_grade(k) - 1) // 2) % 2 == 0 else -v
                             for k, v in self.d.items()})

    def coef(self, k):
        return self.d.get(k, self.alg.zero())

    def std(self):
        """Goldman II.3: the standard parts of the coefficients, {bitmask: float}."""
        out = {}
        for k, v in self.d.items():
            x = v.std() if isinstance(v, Laurent) else v
            if abs(x) > 0:
                out[k] = x
        return out


def mv16(M):
    """the 16 standard-part coefficients of a multivector, indexed by blade bitmask"""
    s = M.std()
    return [float(s.get(k, 0.0)) for k in range(16)]


# --- Goldman II.1: Cl(3,0) (basis e1, e2, e3 stored at bits 0, 1, 2) ---------------------------

CL3 = Algebra([1.0, 1.0, 1.0])


def cl3_vec(v):
    return CL3.vector(vec3(v))


def cl3_cross(u, v):
    """Goldman II.1: u x v = *(u ^ v) with the Hodge star *A = reverse(A) I, I = e123."""
    return (cl3_vec(u) ^ cl3_vec(v)).reverse() * CL3.pseudoscalar()


def cl3_vector_coords(M):
    """the e1, e2, e3 coefficients of a Cl(3,0) multivector"""
    return np.array([M.coef(1), M.coef(2), M.coef(4)], dtype=float)


# --- Goldman II.2: the plane model Cl(3,0,1), e0^2 = 0 -------------------------------------------

PGA = Algebra([0.0, 1.0, 1.0, 1.0])


def _even_from_dq(alg, q, e):
    """O -> 1, (i, j, k) -> (-e23, -e31, -e12), eps_DQ -> -e e0123 (so eps v -> -e (v1 e01 + v2 e02 + v3 e03));
    e = 1 in the plane model, the infinitesimal eps in the point model."""
    m0, a0 = float(q.q0[0]), q.q0[1:4]
    m1, a1 = float(q.q1[0]), q.q1[1:4]
    return alg.mv({0: m0,
                   blade("e23"): -float(a0[0]), blade("e13"): float(a0[1]), blade("e12"): -float(a0[2]),
                   blade("e0123"): e * (-m1),
                   blade("e01"): e * (-float(a1[0])),
                   blade("e02"): e * (-float(a1[1])),
                   blade("e03"): e * (-float(a1[2]))})


def phi(q):
    """Goldman II.2 (algebra): the isomorphism from dual quaternions onto the even subalgebra,
    O -> 1, i -> -e23, j -> -e31, k -> -e12, eps -> -e0123 (signs are this library's choice);
    the quaternion conjugate becomes the reverse."""
    return _even_from_dq(PGA, q, 1.0)


def pga_plane(N, d):
    """Goldman II.2 (geometry): the plane N.x + d = 0 as the vector N1 e1 + N2 e2 + N3 e3 + d e0."""
    N = vec3(N)
    return PGA.vector([d, N[0], N[1], N[2]])


def pga_point(p, m=1.0):
    """Goldman II.2 (geometry): the point p as the trivector m e123 - p1 e023 + p2 e013 - p3 e012,
    the meet of three planes, = phi(O + eps p) e123."""
    p = vec3(p)
    return PGA.mv({blade("e123"): m, blade("e023"): -p[0], blade("e013"): p[1], blade("e012"): -p[2]})


def pga_line(v, m):
    """Goldman II.2 (lines): the line (v, m) as v1 e23 + v2 e31 + v3 e12 + m1 e01 + m2 e02 + m3 e03,
    = -phi(v + eps m) = the meet a ^ b of two planes through it."""
    v, m = vec3(v), vec3(m)
    return PGA.mv({blade("e23"): v[0], blade("e13"): -v[1], blade("e12"): v[2],
                   blade("e01"): m[0], blade("e02"): m[1], blade("e03"): m[2]})


def pga_translator(t):
    """Goldman II.2 (rotors): phi(O + eps t/2) = 1 - e0 t/2."""
    return phi(dq_translation(t))


def pga_rotor(theta, u):
    """Goldman II.2 (rotors): phi(cos + sin u) = cos(theta/2) - sin(theta/2) (u1 e23 + u2 e31 + u3 e12)."""
    return phi(dq_rotation(theta, u))


def pga_apply(R, X):
    """Goldman II.2 (rotors): every grade moves by X -> R X reverse(R)."""
    return R * X * R.reverse()


# The duality D(q0 + q1 eps) = q1 + q0 eps carried to both Clifford models: a signed permutation
# of the blades, the same table in the plane and the point model.
_DUAL = {}
for _a, _b, _s in [("1", "e0123", -1.0), ("e0", "e123", 1.0), ("e1", "e023", -1.0),
                   ("e2", "e013", 1.0), ("e3", "e012", -1.0), ("e01", "e23", 1.0),
                   ("e02", "e13", -1.0), ("e03", "e12", 1.0)]:
    _DUAL[blade(_a)] = (blade(_b), _s)
    _DUAL[blade(_b)] = (blade(_a), _s)


def clifford_dual(M):
    """Goldman II.2 (duality), II.3: e0 <-> e123, e1 <-> e032, e2 <-> e013, e3 <-> e021,
    e01 <-> e23, e02 <-> e31, e03 <-> e12, 1 <-> -e0123 (the dual quaternion D transported;
    the sign on grades 0 and 4 is a choice).  On grades 1 and 2, X ^ D(X) = e0123 for basis blades."""
    r = {}
    for k, v in M.d.items():
        kk, s = _DUAL[k]
        r[kk] = r.get(kk, M.alg.zero()) + v * s
    return MV(M.alg, r)


def pga_join(P, Q_):
    """Goldman II.2 (duality): the line through two points, D(D(P) ^ D(Q)) (direction q - p)."""
    return clifford_dual(clifford_dual(P) ^ clifford_dual(Q_))


def pga_reflect(a, X, grade):
    """Goldman II.2 (versors): reflection in the unit plane a: planes (grade 1) and lines (grade 2)
    X -> -a X a, points (grade 3) X -> +a X a (signs chosen to keep the orientations of the dual
    quaternion reflections)."""
    return (a * X * a).scale({1: -1.0, 2: -1.0, 3: 1.0}[grade])


# --- Goldman II.3: the point model, e0^2 = 1/eps ------------------------------------------------

EPS = Laurent({1: 1.0})
PM = Algebra([Laurent({-1: 1.0}), 1.0, 1.0, 1.0])


def chi(q):
    """Goldman II.3 (algebra): dual quaternion -> point model, as phi but eps_DQ -> -eps e0123;
    a homomorphism in the standard part only (chi(eps)^2 = eps)."""
    return _even_from_dq(PM, q, EPS)


def pm_point(p, m=1.0):
    """Goldman II.3 (geometry): the mass-point m e0 + p (points are vectors in this model)."""
    p = vec3(p)
    return PM.vector([m, p[0], p[1], p[2]])


def pm_vector(v):
    """Goldman II.3 (geometry): the vector v (no e0 part)."""
    v = vec3(v)
    return PM.vector([0.0, v[0], v[1], v[2]])


def pm_plane(N, d):
    """Goldman II.3 (geometry): the plane N.x + d = 0 as d e123 - e0123 N; the join P ^ Q ^ R of
    three points is -pm_plane(N, -N.p) with N = (q - p) x (r - p)."""
    return PM.mv({blade("e123"): d}) - PM.pseudoscalar() * pm_vector(N)


def pm_line(v, m):
    """Goldman II.3 (geometry): the line (v, m) as e0 ^ v + I3 m = v1 e01 + v2 e02 + v3 e03 + m1 e23
    + m2 e31 + m3 e12, = P ^ Q for v = q - p, m = p x q."""
    v, m = vec3(v), vec3(m)
    return PM.mv({blade("e01"): v[0], blade("e02"): v[1], blade("e03"): v[2],
                  blade("e23"): m[0], blade("e13"): -m[1], blade("e12"): m[2]})


def pm_translator(t):
    """Goldman II.3 (transformations): chi(O + eps t/2) = 1 + (eps/2) t e0."""
    return chi(dq_translation(t))


def pm_apply(R, X):
    """Goldman II.3 (transformations): X -> R X reverse(R); read the standard part."""
    return R * X * R.reverse()


def pm_reflect_versor(N, d):
    """Goldman II.3 (transformations): the versor N + eps d e0 of the plane N.x + d = 0 (|N| = 1)."""
    N = vec3(N)
    return PM.vector([EPS * d, N[0], N[1], N[2]])


def pm_reflect(V, X, grade):
    """Goldman II.3 (transformations): reflection with the versor V: points and vectors (grade 1)
    X -> -V X V, lines (2) and planes (3) X -> +V X V (V^-1 = V in the standard part; signs
    chosen to keep the orientations of the dual quaternion reflections)."""
    return (V * X * V).scale({1: -1.0, 2: 1.0, 3: 1.0}[grade])


def pm_meet_planes(P1, P2):
    """Goldman II.3 (geometry): the line where two planes meet, D(D(P1) ^ D(P2))."""
    return clifford_dual(clifford_dual(P1) ^ clifford_dual(P2))


# =============================================================================
# self-checks against plain 4x4 matrices and direct geometry (python3 dualq_reference.py)
# =============================================================================

def _self_check():
    rng = np.random.default_rng(7)
    q = dq_screw(1.1, 0.7, rng.normal(size=3), rng.normal(size=3))
    M = dq_to_mat4(q)
    p, n = rng.normal(size=3), unit(rng.normal(size=3))
    v, m = line_coords(dq_line_two_points(p, p + n))
    checks = {
        "unit: q q^* = 1": np.allclose((q * q.conj()).as8(), ONE.as8()),
        "point: q X q^dagger = M p": np.allclose(point_coords(act_point(q, dq_point(p))), (M @ [*p, 1])[:3]),
        "line: q L q^* keeps the points": np.allclose(
            line_coords(act_line(q, dq_line(v, m)))[1],
            np.cross((M @ [*p, 1])[:3], M[:3, :3] @ v)),
        "matrix round trip": np.allclose(mat4_to_dq(M).as8(), q.as8() * np.sign(q.q0[0])),
        "log/exp": np.allclose(dq_exp(dq_log(q)).as8(), q.as8()),
        "sclerp ends": np.allclose(sclerp(ONE, q, 1.0).as8(), q.as8()),
        "perspective = matrix": np.allclose(
            dq_perspective([0, 0, 5], [0, 0, 0], [0, 0, 1], dq_point(p)).as8()[[4 + 1, 4 + 2, 4 + 3, 0]] * 5,
            mat_perspective([0, 0, 5], [0, 0, 0], [0, 0, 1]) @ [*p, 1]),
        "plane model = dual quaternions": np.allclose(
            mv16(pga_apply(phi(q), pga_point(p))), mv16(pga_point(point_coords(act_point(q, dq_point(p)))))),
        "point model = dual quaternions": np.allclose(
            [pm_apply(chi(q), pm_point(p)).std().get(1 << i, 0.0) for i in (1, 2, 3)],
            point_coords(act_point(q, dq_point(p)))),
    }
    for name, ok in checks.items():
        print(("ok    " if ok else "FAIL  ") + name)
    failed = sum(not ok for ok in checks.values())
    print(f"{len(checks) - failed} passed, {failed} failed")
    return failed == 0


if __name__ == "__main__":
    raise SystemExit(0 if _self_check() else 1)
