# The coherent part of the rounding of x + h v on `spring`: x sits on the grid of
# u = ulp(x) = 2^-20, so fl(x + h v) - (x + h v) = u g(h v / u), g(y) = round(y) - y,
# a fixed function of v. Each displacement d at velocity v shifts the phase by
# d v / A^2 (w = 1), so one period shifts it by
#   dth = (u / (h A)) int_0^{2 pi} g(Y cos t) cos t dt,   Y = h A / u,
# the same every period: a frequency error, a position error growing as t.
# Stationary phase at the velocity's extremes: rms over frac(Y) of dth
#   = 2 sqrt(zeta(3) / (2 pi^2)) (u / (h A))^{3/2} = 0.4935 (u / (h A))^{3/2}.
# Here: the predicted position error of every member of the amplitude-spread
# ensemble (sim_spring_spread.py), against rk4's measured error there (whose
# truncation is negligible at these h), and the ensemble medians.
import json, numpy as np
import sim_spring as s
f32 = np.float32
u = 2.0 ** -20; L = 0.5; OI = s.OI
tj = OI * np.arange(1, 11)
v0 = np.array([f32(0.4 * (1 + 0.02 * j / 31)) for j in range(32)], dtype=f32).astype(float)
xi0 = float(f32(10.3)) - 10
A = np.sqrt(xi0 ** 2 + v0 ** 2)
t = np.linspace(0, 2 * np.pi, 2_000_001)
def dtheta(h, a):
    Y = h * a / u
    y = Y * np.cos(t); g = np.round(y) - y
    return (u / (h * a)) * np.trapz(g * np.cos(t), t)
sigma = u / np.sqrt(12)
from theory import kappa
km = 1.28  # from theory.py
meas = json.load(open("spread_rk4.json"))
print(" k      h      coherent med   walk R sqrt(n)   sqrt(sum sq) med   measured rk4 med   10-90%        corr(log pred, log meas)")
for k in range(6, 14):
    h = OI / 2 ** k
    pred = []
    for a, w0 in zip(A, v0):
        th = dtheta(h, a)
        vj = -xi0 * np.sin(tj) + w0 * np.cos(tj)
        pred.append(np.max(np.abs(th * tj / (2 * np.pi) * vj)) / L)
    pred = np.array(pred)
    walk = km * sigma / (L * np.sqrt(2)) * np.sqrt(10 * 2 ** k)
    tot = np.sqrt(pred ** 2 + walk ** 2)
    m = meas[str(k)]
    e, _ = s.errors("rk4", k, np.full(32, f32(10.3), dtype=f32), v0.astype(f32)) if k <= 11 else (None, None)
    corr = np.corrcoef(np.log(tot), np.log(e))[0, 1] if e is not None else float("nan")
    print(f"{k:2d} {h:.3e}  {np.median(pred):.3e}      {walk:.3e}        {np.median(tot):.3e}          {m['med']:.3e}   [{m['q10']:.1e},{m['q90']:.1e}]   {corr:.2f}")
    print(f"    stationary-phase rms {1.37 * 0.4935 * (u / (h * 0.5)) ** 1.5:.3e}, computed rms {np.sqrt(np.mean(pred**2)):.3e}")
