import mpmath as mp
mp.mp.dps = 50
def fit(f, a, b, n):
    poly, err = mp.chebyfit(f, [a, b], n, error=True)
    return poly[::-1], err  # ascending
pi4 = mp.pi/4
# sin r = r + r^3 * P(r^2); P(u) = (sin(sqrt u) - sqrt u)/u^1.5
def sP(u):
    if u == 0: return mp.mpf(-1)/6
    s = mp.sqrt(u); return (mp.sin(s)-s)/(u*s)
def cQ(u):
    if u == 0: return mp.mpf(1)/24
    s = mp.sqrt(u); return (mp.cos(s)-1+u/2)/(u*u)
# atan z = z + z^3 A(z^2), |z| <= tan(pi/8)
t8 = mp.mpf(1)/2  # the reduction makes |z| <= 1/2
def aA(u):
    if u == 0: return mp.mpf(-1)/3
    s = mp.sqrt(u); return (mp.atan(s)-s)/(u*s)
for name, f, b in [("sin", sP, pi4**2), ("cos", cQ, pi4**2), ("atan", aA, t8**2)]:
    for n in range(2, 13):
        p, e = fit(f, 0, b, n)
        # relative error contribution: sin: r^2*e/1 ; cos: r^4 e ; atan: z^2 e
        scale = b if name != "cos" else b*b
        print(name, n, mp.nstr(e*scale, 3), [mp.nstr(c, 20) for c in p])
print("----")
import struct
def f32(x): return struct.unpack('f', struct.pack('f', float(x)))[0]
for name, f, b, nf, nd in [("sin", sP, pi4**2, 3, 6), ("cos", cQ, pi4**2, 3, 6), ("atan", aA, t8**2, 6, 12)]:
    pf, _ = fit(f, 0, b, nf); pd, _ = fit(f, 0, b, nd)
    print(name, "float", ", ".join("%.9gf" % f32(c) for c in pf))
    print(name, "double", ", ".join("%.17g" % float(c) for c in pd))
