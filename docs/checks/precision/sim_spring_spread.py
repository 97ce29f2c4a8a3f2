# As sim_spring.py, but the ensemble spreads the amplitude: v0 = fl(0.4 (1 + 0.02 j / 31)),
# j = 0..31 (x0 = fl(10.3)). At small h the rounding error of x + h v is a
# deterministic function of h v / ulp(x) near the velocity's extremes; ulp
# perturbations of the initial state leave it unchanged, a 2% spread of the
# amplitude samples it. Symplectic Euler's truncation constant depends on xi0 only.
import sys, json, numpy as np, sim_spring as s
f32 = np.float32
x0 = np.full(32, f32(10.3), dtype=f32)
v0 = np.array([f32(0.4 * (1 + 0.02 * j / 31)) for j in range(32)], dtype=f32)
method = sys.argv[1]; kmin, kmax = int(sys.argv[2]), int(sys.argv[3]); res = {}
for k in range(kmin, kmax + 1):
    e, _ = s.errors(method, k, x0, v0)
    q = np.quantile(e, [0.1, 0.5, 0.9])
    res[k] = dict(h=s.OI / 2 ** k, mean=float(e.mean()), q10=float(q[0]), med=float(q[1]), q90=float(q[2]))
    print(f"{method} spread k={k:2d} h={s.OI/2**k:.4e} mean={e.mean():.3e} med={q[1]:.3e} 10-90%=[{q[0]:.2e},{q[2]:.2e}]", flush=True)
json.dump(res, open(f"spread_{method}.json", "w"), indent=1)
