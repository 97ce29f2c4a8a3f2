# odeval's own float runs against the page's theory: reads the tables of
#   odeval convergence -p spring -i symplectic-euler -i velocity-verlet -i rk4 -i explicit-euler \
#       --precision both --out RESULTS
# and prints, per method, the smallest float error and its dt (the float
# ladder goes on until the error turns upward), the theory's E* and h* (walk
# only, and with the coherent term: as table.py), the points the fit left out
# for float's rounding and the fitted orders in float and double.
import csv, datetime, platform, sys
import numpy as np
from scipy.optimize import minimize_scalar
import theory as th

def cpu():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"): return line.split(":", 1)[1].strip()
    return platform.machine()

folder = sys.argv[1]
points = list(csv.DictReader(open(f"{folder}/convergence.csv")))
fits = {(r["integrator"], r["precision"]): r for r in csv.DictReader(open(f"{folder}/convergence_fits.csv"))
        if r["problem"] == "spring"}
u, L, T, A = th.u, th.L, th.T, 0.5
R = 1.280 * th.sigma / (L * np.sqrt(2))
K = 0.4935 * (u / A) ** 1.5 * (A / L) / (2 * np.pi)
date = datetime.date.today().isoformat()
print(f"`odeval convergence -p spring --precision both` ({date}, {cpu()}, GCC, no FMA):\n")
print("| method | smallest float error (h) | walk-only E* (h*) | full-model E* (h*) | float ladder: dt run, left out for float's rounding | fitted order, float / double |")
print("|---|---|---|---|---|---|")
for m in ["symplectic-euler", "velocity-verlet", "rk4", "explicit-euler"]:
    f, d = fits.get((m, "float")), fits.get((m, "double"))
    if f is None or d is None: continue
    p, C = th.lead[m]
    hs = (R * np.sqrt(T) / (2 * p * C)) ** (2 / (2 * p + 1)); Es = (2 * p + 1) * C * hs ** p
    model = lambda lh: np.log(C * np.exp(lh) ** p + np.hypot(R * np.sqrt(T / np.exp(lh)), K * T * np.exp(lh) ** -1.5))
    r = minimize_scalar(model, bounds=(np.log(1e-6), np.log(0.3)), method="bounded")
    mine = [q for q in points if q["problem"] == "spring" and q["integrator"] == m and q["precision"] == "float"]
    why = f["left_out"].split("at the integrator's rounding:")
    rounding = len(why[1].split(";")[0].split(",")) if len(why) > 1 else 0
    turns = " (turns up)" if f["error_turns_up"] == "true" else ""
    order = lambda row: f"{float(row['order']):.3f}" if row["order"] else "no fit"
    print(f"| {m} | {float(f['smallest_error']):.2e} ({float(f['dt_of_smallest_error']):.2e}){turns} | {Es:.2e} ({hs:.2e}) | "
          f"{np.exp(r.fun):.2e} ({np.exp(r.x):.2e}) | {len(mine)}, {rounding} | {order(f)} / {order(d)} |")
