# Energy error in float32 of the methods' equations over long runs.
# spring: drift dt 0.1, 300 periods (the drift study's) and 3000 periods;
#   the modified energy of symplectic Euler, Ht = (v^2 + xi^2 - h xi v) / 2,
#   is conserved exactly by the exact map: its change is rounding alone.
# kepler-eccentric (e = 0.6, m = 0.5 each, G = 1, drift dt 0.02, 300 periods).
# Energies in float64 from the float state; E_s = 0.25 (spring), 0.125 (Kepler).
# Envelope exponent as the drift classifier: maxima of 8 equal windows of the
# 240 samples, the first left out, log max vs log t (window end) least squares.
import sys, numpy as np
f32 = np.float32
rng = np.random.default_rng(7)

def envelope_exponent(t, e):
    idx = np.array_split(np.arange(len(t)), 8)[1:]
    tm = np.array([t[i[-1]] for i in idx]); em = np.array([np.max(e[i]) for i in idx])
    return np.polyfit(np.log(tm), np.log(em), 1)[0]

def sample_steps(n, count=240):
    # golden-ratio jittered sample steps, as the drift study
    g = (np.sqrt(5) - 1) / 2
    k = np.arange(1, count + 1)
    s = np.floor((k - 1 + (k * g) % 1.0) * n / count).astype(np.int64) + 1
    return np.unique(np.clip(s, 1, n))

def spring(method, h, periods, members=32, dtype=f32):
    n = int(round(periods * 2 * np.pi / h)); S = sample_steps(n)
    x = np.full(members, dtype(10.3), dtype=dtype); v = (np.float32(0.4) + np.arange(members, dtype=f32) * np.spacing(f32(0.4))).astype(dtype)
    hf = dtype(h); h2 = dtype(hf / dtype(2)); h6 = dtype(hf / dtype(6)); two = dtype(2); ten = dtype(10)
    acc = lambda x: -(x - ten)
    E0 = 0.5 * v.astype(float) ** 2 + 0.5 * (x.astype(float) - 10) ** 2
    xi = x.astype(float) - 10; H0 = 0.5 * (v.astype(float) ** 2 + xi ** 2 - float(hf) * xi * v.astype(float))
    dE, dH = [], []; a = acc(x); si = 0
    for step in range(1, n + 1):
        if method == "symplectic-euler":
            v = v + hf * acc(x); x = x + hf * v
        elif method == "velocity-verlet":
            v = v + h2 * a; x = x + hf * v; a = acc(x); v = v + h2 * a
        elif method == "rk4":
            a1 = acc(x); sx = v; sv = a1; xs = x + h2 * v; vs = v + h2 * a1
            a2 = acc(xs); sx = sx + two * vs; sv = sv + two * a2; xs = x + h2 * vs; vs = v + h2 * a2
            a3 = acc(xs); sx = sx + two * vs; sv = sv + two * a3; xs = x + hf * vs; vs = v + hf * a3
            a4 = acc(xs); x = x + h6 * (sx + vs); v = v + h6 * (sv + a4)
        if si < len(S) and step == S[si]:
            xd = x.astype(float) - 10; vd = v.astype(float)
            dE.append(np.abs(0.5 * vd ** 2 + 0.5 * xd ** 2 - E0) / 0.25)
            dH.append(np.abs(0.5 * (vd ** 2 + xd ** 2 - float(hf) * xd * vd) - H0) / 0.25)
            si += 1
    return S * h, np.array(dE), np.array(dH), n

def kepler(method, h, periods, members=16, dtype=f32):
    n = int(round(periods * 2 * np.pi / h)); S = sample_steps(n)
    e = 0.6; q0 = 1 - e; w0 = np.sqrt((1 + e) / (1 - e))
    # bodies 1, 2 (x, y); members differ by ulps of body 2's initial velocity
    X = np.zeros((4, members), dtype=dtype); V = np.zeros((4, members), dtype=dtype)
    X[0] = dtype(-q0 / 2); X[2] = dtype(q0 / 2)
    V[1] = dtype(-w0 / 2); V[3] = dtype(w0 / 2) + np.arange(members).astype(dtype) * np.spacing(dtype(w0 / 2))
    hf = dtype(h); h2 = dtype(hf / dtype(2)); q = dtype(0.25); two = dtype(2)
    def acc(X):
        dx = X[2] - X[0]; dy = X[3] - X[1]
        s = dx * dx + dy * dy + dtype(0)
        c = q / (s * np.sqrt(s))
        fx = c * dx; fy = c * dy
        return np.array([fx * two, fy * two, -fx * two, -fy * two])   # inverse mass 2: exact
    def energy(X, V):
        Xd = X.astype(float); Vd = V.astype(float)
        r = np.hypot(Xd[2] - Xd[0], Xd[3] - Xd[1])
        return 0.25 * np.sum(Vd ** 2, axis=0) - 0.25 / r
    E0 = energy(X, V); dE = []; A = acc(X); si = 0
    for step in range(1, n + 1):
        if method == "symplectic-euler":
            V = V + hf * acc(X); X = X + hf * V
        elif method == "velocity-verlet":
            V = V + h2 * A; X = X + hf * V; A = acc(X); V = V + h2 * A
        if si < len(S) and step == S[si]:
            dE.append(np.abs(energy(X, V) - E0) / 0.125); si += 1
    return S * h, np.array(dE), n

if __name__ == "__main__":
    what = sys.argv[1]
    if what == "spring":
        for method, periods in [("symplectic-euler", 300), ("velocity-verlet", 300), ("rk4", 300), ("symplectic-euler", 3000)]:
            for name, dt in [("float32", f32), ("float64", np.float64)]:
                t, dE, dH, n = spring(method, 0.1, periods, dtype=dt)
                pE = [envelope_exponent(t, dE[:, m]) for m in range(dE.shape[1])]
                pH = [envelope_exponent(t, dH[:, m]) for m in range(dH.shape[1])]
                sdH = np.sqrt(np.mean(dH[-1] ** 2)) if method == "symplectic-euler" else float("nan")
                print(f"spring {method} {name} periods={periods} n={n}: max|dE|/Es median={np.median(dE.max(0)):.3e}"
                      f" (max over members {dE.max():.3e}); E-envelope exponent median={np.median(pE):.3f}"
                      f" [{np.min(pE):.2f},{np.max(pE):.2f}]; modified-energy walk: rms final={sdH:.3e}"
                      f" max-over-run median={np.median(dH.max(0)):.3e} max={dH.max():.3e}, exponent median={np.median(pH):.3f}"
                      f" [{np.min(pH):.2f},{np.max(pH):.2f}]", flush=True)
    else:
        for method in ["symplectic-euler", "velocity-verlet"]:
            out = {}
            for name, dt in [("float32", f32), ("float64", np.float64)]:
                t, dE, n = kepler(method, 0.02, 300, dtype=dt); out[name] = dE
                pE = [envelope_exponent(t, dE[:, m]) for m in range(dE.shape[1])]
                print(f"kepler {method} {name} n={n}: max|dE|/Es median={np.median(dE.max(0)):.3e};"
                      f" envelope exponent median={np.median(pE):.3f} [{np.min(pE):.2f},{np.max(pE):.2f}]", flush=True)
            d = np.abs(out["float32"] - out["float64"])
            pD = [envelope_exponent(t, d[:, m]) for m in range(d.shape[1])]
            print(f"kepler {method} |E_f32 - E_f64| (signed diff of |errors|): median max={np.median(d.max(0)):.3e},"
                  f" exponent median={np.median(pD):.3f} [{np.min(pD):.2f},{np.max(pD):.2f}]", flush=True)
