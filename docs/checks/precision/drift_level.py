# The drift classifier's rounding level in float, 3 u sqrt(n) G (docs/drift.md),
# checked on independent float32 runs of the methods' equations (numpy, every
# operation rounded; energy.py's runs). G = the largest over the samples of the
# sum over coordinates of (|x_c f_c| + m v_c^2) / E_s. The walk: symplectic
# Euler's modified energy (an exact invariant of its map), whose change is
# rounding alone; its sd over 64 members against the bound u sqrt(n) G / sqrt(3).
import numpy as np, energy as en
f32 = np.float32; u = 2.0 ** -24
h = 0.1; members = 64; periods = 300
n = int(round(periods * 2 * np.pi / h)); S = en.sample_steps(n)
x = np.full(members, f32(10.3)); v = f32(0.4) + np.arange(members, dtype=f32) * np.spacing(f32(0.4))
hf = f32(h); ten = f32(10)
xi = x.astype(float) - 10; H0 = 0.5 * (v.astype(float) ** 2 + xi ** 2 - float(hf) * xi * v.astype(float))
G = (np.abs(x.astype(float) * (-(x.astype(float) - 10))) + v.astype(float) ** 2) / 0.25
dH = []; si = 0
for step in range(1, n + 1):
    v = v + hf * (-(x - ten)); x = x + hf * v
    if si < len(S) and step == S[si]:
        xd = x.astype(float); vd = v.astype(float)
        G = np.maximum(G, (np.abs(xd * (-(xd - 10))) + vd ** 2) / 0.25)
        dH.append(0.5 * (vd ** 2 + (xd - 10) ** 2 - float(hf) * (xd - 10) * vd) - H0); si += 1
dH = np.array(dH) / 0.25
print(f"spring SE h=0.1 300 periods n={n}: G over samples median {np.median(G):.4f} [{G.min():.4f},{G.max():.4f}]")
bound = u * np.sqrt(n) * G.max() / np.sqrt(3); level = 3 * u * np.sqrt(n) * G.max()
sd_end = np.sqrt(np.mean(dH[-1] ** 2)); maxrun = np.abs(dH).max(axis=0)
print(f"  walk sd at end {sd_end:.3e}; bound u sqrt(n) G / sqrt(3) = {bound:.3e} (sd/bound {sd_end/bound:.3f})")
print(f"  level 3 u sqrt(n) G = {level:.4e}; max over run of |walk|: median {np.median(maxrun):.3e}, largest {maxrun.max():.3e} ({maxrun.max()/level:.3f} of level)")
# the energy error itself (truncation + walk) against the level, each method
for method in ["symplectic-euler", "velocity-verlet", "rk4"]:
    t, dE, _, n2 = en.spring(method, 0.1, 300, members=16)
    print(f"  {method}: max|E-E0|/Es median {np.median(dE.max(0)):.3e}, vs level {level:.3e}")
# kepler-eccentric: G at pericentre (bodies m = 0.5, e = 0.6, q0 = 0.4, G = 1, E_s = 0.125)
e = 0.6; q0 = 1 - e; w0 = np.sqrt((1 + e) / (1 - e))
x1 = np.array([-q0 / 2, 0]); x2 = -x1; v1 = np.array([0, -w0 / 2]); v2 = -v1
d = x2 - x1; r = np.linalg.norm(d); f2 = -0.25 * d / r ** 3; f1 = -f2
Gk = (np.sum(np.abs(x1 * f1)) + np.sum(np.abs(x2 * f2)) + 0.5 * np.sum(v1 ** 2) + 0.5 * np.sum(v2 ** 2)) / 0.125
nk = int(round(300 * 2 * np.pi / 0.02))
print(f"kepler-eccentric: G at pericentre {Gk:.4f}; n = {nk}; level 3 u sqrt(n) G = {3*u*np.sqrt(nk)*Gk:.4e}")
print(f"double: spring level 3 u sqrt(n) G = {3*2.0**-53*np.sqrt(n)*G.max():.3e}; kepler {3*2.0**-53*np.sqrt(nk)*Gk:.3e}")
