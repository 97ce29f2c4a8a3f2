# The page's tables: theory (theory.py's constants, and the coherent term of
# coherent.py) against the float32 simulations (sim_spring.py: 64 members one
# ulp apart; sim_spring_spread.py: 32 members spread 2% in amplitude).
import json, platform, datetime, numpy as np
from scipy.optimize import minimize_scalar
import theory as th

def cpu():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"): return line.split(":", 1)[1].strip()
    return platform.machine()

u, L, T = th.u, th.L, th.T
km = 1.280
R = km * th.sigma / (L * np.sqrt(2))
A = 0.5
K = 0.4935 * (u / A) ** 1.5 * (A / L) / (2 * np.pi)    # coherent: K T h^-3/2 (rms)
walk = lambda h: R * np.sqrt(T / h)
coh = lambda h: K * T * h ** -1.5
date = datetime.date.today().isoformat()
print(f"Spring, float32 equations (numpy {np.__version__}, no FMA), {date}, {cpu()}; errors / L at the 11 outputs, T = {T:.3f}\n")
print("| method | p | C | walk-only h* | walk-only E* | full-model h* | full-model E* | measured floor, ulp ensemble (h) | measured floor, amplitude ensemble (h) |")
print("|---|---|---|---|---|---|---|---|---|")
for m in ["symplectic-euler", "velocity-verlet", "rk4", "explicit-euler"]:
    p, C = th.lead[m]
    hs = (R * np.sqrt(T) / (2 * p * C)) ** (2 / (2 * p + 1)); Es = (2 * p + 1) * C * hs ** p
    f = lambda lh: np.log(C * np.exp(lh) ** p + np.hypot(walk(np.exp(lh)), coh(np.exp(lh))))
    r = minimize_scalar(f, bounds=(np.log(1e-6), np.log(0.3)), method="bounded")
    hf, Ef = np.exp(r.x), np.exp(r.fun)
    cells = []
    for fn in [f"spring_{m}.json", f"spread_{m}.json"]:
        try:
            d = json.load(open(fn)); k = min(d, key=lambda k: d[k]["med"])
            cells.append(f"{d[k]['med']:.2e} ({d[k]['h']:.2e})")
        except FileNotFoundError:
            cells.append("—")
    print(f"| {m} | {p} | {C:.3f} | {hs:.2e} | {Es:.2e} | {hf:.2e} | {Ef:.2e} | {cells[0]} | {cells[1]} |")

print(f"\nRounding alone: rk4's error (truncation below 1e-7 from h = 0.027 down), amplitude ensemble; {date}, {cpu()}\n")
print("| h | n | random walk R sqrt(n) | coherent K T h^-3/2 (rms) | measured median | measured 10%-90% |")
print("|---|---|---|---|---|---|")
d = json.load(open("spread_rk4.json"))
for k in sorted(d, key=int):
    if int(k) < 5: continue
    h = d[k]["h"]; n = 10 * 2 ** int(k)
    print(f"| {h:.2e} | {n} | {walk(h):.2e} | {coh(h):.2e} | {d[k]['med']:.2e} | {d[k]['q10']:.1e} - {d[k]['q90']:.1e} |")
print(f"\nR = {R:.3e}, K = {K:.3e}, sigma = {th.sigma:.3e}")
