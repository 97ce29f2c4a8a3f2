# The rounding walk of the energy in float32, isolated from the bounded
# truncation oscillation, and its growth exponent (ensemble rms vs t):
#  spring: symplectic Euler's modified energy Ht = (v^2 + xi^2 - h xi v) / 2, exact
#          invariant of its map; h = 0.1, 3000 periods, 64 members (v0 + j ulp).
#  kepler-eccentric: symplectic Euler, h = 0.02, 300 periods, 16 members; the
#          energy averaged over windows of 314 steps (one period), float32 run
#          minus the float64 run of the same equations (which removes what the
#          windows leave of the truncation oscillation).
#  theory: per step, each coordinate q rounds with sd ulp(q)/sqrt(12), moving E by
#          dE/dq times it: sd(E walk) = sqrt(sum over steps and coordinates of
#          (dE/dq ulp(q))^2 / 12) / E_s, summed along the float64 trajectory.
#  rk4 on spring (h = 0.1, 300 periods, 64 members): the drift classifier's
#          envelope exponent, float32 vs float64.
import numpy as np, energy as en
f32 = np.float32

def fit(t, y):
    m = t >= t[-1] / 8
    return np.polyfit(np.log(t[m]), np.log(y[m]), 1)[0]

# spring
h = 0.1; members = 64; periods = 3000
n = int(round(periods * 2 * np.pi / h)); S = en.sample_steps(n)
x = np.full(members, f32(10.3)); v = f32(0.4) + np.arange(members, dtype=f32) * np.spacing(f32(0.4))
hf = f32(h); ten = f32(10)
xi = x.astype(float) - 10; H0 = 0.5 * (v.astype(float) ** 2 + xi ** 2 - float(hf) * xi * v.astype(float))
dH = []; si = 0
for step in range(1, n + 1):
    v = v + hf * (-(x - ten)); x = x + hf * v
    if si < len(S) and step == S[si]:
        xd = x.astype(float) - 10; vd = v.astype(float)
        dH.append(0.5 * (vd ** 2 + xd ** 2 - float(hf) * xd * vd) - H0); si += 1
dH = np.array(dH) / 0.25; t = S * h
rms = np.sqrt(np.mean(dH ** 2, axis=1))
sigma = 2.0 ** -20 / np.sqrt(12)
theory = sigma * np.sqrt(S / 2) / 0.5   # sd = sigma A sqrt(n/2) / (k A^2)
print(f"spring SE modified-energy walk: exponent of ensemble rms = {fit(t, rms):.3f}; rms/theory at end = {rms[-1]/theory[-1]:.3f},"
      f" at 300 periods = {rms[np.searchsorted(t, 300*2*np.pi)]/theory[np.searchsorted(t, 300*2*np.pi)]:.3f};"
      f" theory at 300 periods {theory[np.searchsorted(t, 300*2*np.pi)]:.3e}, at 3000 {theory[-1]:.3e}")
maxdev = np.max(np.abs(dH), axis=0)
lvl = 2.0 ** -24 * np.sqrt(n) * 10.5 / 0.5
print(f"  max over run |dHt|/Es: median {np.median(maxdev):.3e}, largest {maxdev.max():.3e}; u sqrt(n) |x|max / L = {lvl:.3e}; ratio largest/that = {maxdev.max()/lvl:.3f}")
n300 = int(round(300 * 2 * np.pi / h)); m300 = S <= n300
md300 = np.max(np.abs(dH[m300]), axis=0); lvl300 = 2.0 ** -24 * np.sqrt(n300) * 10.5 / 0.5
print(f"  300 periods: max |dHt|/Es median {np.median(md300):.3e}, largest {md300.max():.3e}; u sqrt(n)|x|max/L = {lvl300:.3e}; largest/that = {md300.max()/lvl300:.3f}")

# rk4 classifier exponent
for name, dt in [("float32", f32), ("float64", np.float64)]:
    t4, dE, _, n4 = en.spring("rk4", 0.1, 300, members=64, dtype=dt)
    p = np.array([en.envelope_exponent(t4, dE[:, m]) for m in range(dE.shape[1])])
    print(f"spring rk4 {name}: envelope exponent median {np.median(p):.3f}, range [{p.min():.2f},{p.max():.2f}], "
          f"fraction below 0.3 (classed bounded) {np.mean(p < 0.3):.2f}; max|dE|/Es median {np.median(dE.max(0)):.3e}")

# kepler
h = 0.02; members = int(__import__('os').environ.get('KEPLER_MEMBERS', '16')); periods = 300; W = 314
n = int(round(periods * 2 * np.pi / h)); nw = n // W
def kep(dtype):
    e = 0.6; q0 = 1 - e; w0 = np.sqrt((1 + e) / (1 - e))
    X = np.zeros((4, members), dtype=dtype); V = np.zeros((4, members), dtype=dtype)
    X[0] = dtype(-q0 / 2); X[2] = dtype(q0 / 2)
    V[1] = dtype(-w0 / 2); V[3] = dtype(w0 / 2) + np.arange(members).astype(dtype) * np.spacing(np.float32(w0 / 2)).astype(dtype)
    hf = dtype(h); q = dtype(0.25); two = dtype(2)
    Eb = np.zeros((nw, members)); var = np.zeros(members)
    acc_sum = np.zeros(members)
    for step in range(nw * W):
        dx = X[2] - X[0]; dy = X[3] - X[1]; s = dx * dx + dy * dy
        c = q / (s * np.sqrt(s)); fx = c * dx; fy = c * dy
        V = V + hf * np.array([fx * two, fy * two, -fx * two, -fy * two]); X = X + hf * V
        Xd = X.astype(float); Vd = V.astype(float)
        r = np.hypot(Xd[2] - Xd[0], Xd[3] - Xd[1])
        E = 0.25 * np.sum(Vd ** 2, axis=0) - 0.25 / r
        acc_sum += E
        if (step + 1) % W == 0:
            Eb[(step + 1) // W - 1] = acc_sum / W; acc_sum[:] = 0
        if dtype is np.float64:
            # dE/dq (force, minus) and dE/dv = m v, times ulp of each float32 coordinate
            gx = 0.25 * (Xd[2] - Xd[0]) / r ** 3; gy = 0.25 * (Xd[3] - Xd[1]) / r ** 3
            gq = np.array([gx, gy, -gx, -gy]); gv = 0.5 * Vd
            uq = np.spacing(np.abs(Xd).astype(f32)).astype(float); uv = np.spacing(np.abs(Vd).astype(f32)).astype(float)
            var += np.sum((gq * uq) ** 2 + (gv * uv) ** 2, axis=0) / 12
    return Eb, var
Ef, _ = kep(f32); Ed, var = kep(np.float64)
d = (Ef - Ed) / 0.125; d = d - d[0]
tw = (np.arange(nw) + 1) * W * h
rms = np.sqrt(np.mean(d ** 2, axis=1))
th = np.sqrt(var) / 0.125   # var is already summed over the run's steps
print(f"kepler SE orbit-averaged energy walk (f32 - f64): exponent of ensemble rms = {fit(tw[1:], rms[1:]):.3f};"
      f" rms at 300 periods {rms[-1]:.3e}, theory rms {np.sqrt(np.mean(th**2)):.3e} (ratio {rms[-1]/np.sqrt(np.mean(th**2)):.2f}); steps {nw*W}")
