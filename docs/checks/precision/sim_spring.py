# Independent float32 simulation of the methods' equations on `spring`
# (anchor at the origin, rest 10, k = m = 1, x0 = 10.3, v0 = 0.4), every
# operation a numpy float32 add or multiply (each rounds: no FMA), against
# the closed form in float64 from each member's own float initial state.
# Ensemble: x0 = fl(10.3) + i ulp, v0 = fl(0.4) + j ulp(0.4): different
# roundings, same truncation. Member (0, 0) is also measured against the
# problem's double initial state (10.3, 0.4), as the study would.
import sys, json, numpy as np
f32 = np.float32
OI = 0.137 * 2 * np.pi
L = 0.5
TEN = f32(10)

def accel(x):
    return -(x - TEN)          # exact: sqrt(x*x) = x and x - 10 are exact here

def run(method, k, x, v):
    h = OI / 2 ** k
    hf = f32(h); h2 = f32(hf / f32(2)); h6 = f32(hf / f32(6)); two = f32(2)
    steps = 2 ** k
    outs = []
    a = accel(x)
    for j in range(10):
        for _ in range(steps):
            if method == "symplectic-euler":
                v = v + hf * accel(x); x = x + hf * v
            elif method == "explicit-euler":
                a = accel(x); x = x + hf * v; v = v + hf * a
            elif method == "velocity-verlet":
                v = v + h2 * a; x = x + hf * v; a = accel(x); v = v + h2 * a
            elif method == "rk4":
                a1 = accel(x)
                sx = v; sv = a1; xs = x + h2 * v; vs = v + h2 * a1
                a2 = accel(xs)
                sx = sx + two * vs; sv = sv + two * a2; xs = x + h2 * vs; vs = v + h2 * a2
                a3 = accel(xs)
                sx = sx + two * vs; sv = sv + two * a3; xs = x + hf * vs; vs = v + hf * a3
                a4 = accel(xs)
                x = x + h6 * (sx + vs); v = v + h6 * (sv + a4)
        outs.append(x.astype(np.float64))
    return np.array(outs)  # (10, members)

def ensemble(nx=4, nv=16):
    x0 = f32(10.3); v0 = f32(0.4)
    ux = np.spacing(x0); uv = np.spacing(v0)
    xs, vs = [], []
    for i in range(nx):
        for j in range(nv):
            xs.append(x0 + f32(i) * ux); vs.append(v0 + f32(j) * uv)
    return np.array(xs, dtype=f32), np.array(vs, dtype=f32)

def errors(method, k, x0, v0):
    tj = OI * np.arange(1, 11)
    X = run(method, k, x0.copy(), v0.copy())
    xi0 = x0.astype(np.float64) - 10.0; w0 = v0.astype(np.float64)
    ref = 10.0 + xi0[None, :] * np.cos(tj)[:, None] + w0[None, :] * np.sin(tj)[:, None]
    e_own = np.max(np.abs(X - ref), axis=0) / L
    ref_d = 10.0 + 0.3 * np.cos(tj) + 0.4 * np.sin(tj)
    e_dbl = np.max(np.abs(X[:, 0] - ref_d)) / L
    e_dbl = max(e_dbl, abs(float(x0[0]) - 10.3) / L)     # t = 0 output
    return e_own, e_dbl

if __name__ == "__main__":
    method = sys.argv[1]; kmin, kmax = int(sys.argv[2]), int(sys.argv[3])
    x0, v0 = ensemble()
    res = {}
    for k in range(kmin, kmax + 1):
        e, ed = errors(method, k, x0, v0)
        q = np.quantile(e, [0.1, 0.5, 0.9])
        res[k] = dict(h=OI / 2 ** k, mean=float(e.mean()), q10=float(q[0]), med=float(q[1]), q90=float(q[2]),
                      min=float(e.min()), max=float(e.max()), member0_vs_double=float(ed))
        print(f"{method} k={k:2d} h={OI/2**k:.4e} mean={e.mean():.3e} med={q[1]:.3e} 10-90%=[{q[0]:.2e},{q[2]:.2e}] "
              f"vs-double(member0)={ed:.3e}", flush=True)
    json.dump(res, open(f"spring_{method}.json", "w"), indent=1)
