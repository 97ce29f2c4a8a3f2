# Theory of the float error on `spring` (k = m = 1, w = 1, xi0 = 0.3, v0 = 0.4,
# L = 0.5, outputs t_j = j * 0.137 * 2 pi, j = 0..10, T = t_10).
#   truncation: leading term of each method's global error, derived from its
#               linear map (constants C below), and the exact map's error;
#   rounding:   each step rounds x (|x| ~ 10.3, ulp 2^-20) to nearest:
#               uniform on [-u/2, u/2], sd u / sqrt(12); the neutrally stable
#               oscillator carries each one as a permanent rotation, so
#               e_x(t) = sum_n d_n cos(t - t_n), sd u sqrt(t / (2 h)) / sqrt(12).
#               The metric's max over the outputs: kappa from Monte Carlo.
import numpy as np

w, xi0, v0, L = 1.0, 0.3, 0.4, 0.5
OI = 0.137 * 2 * np.pi
tj = OI * np.arange(0, 11)
T = tj[-1]
u = 2.0 ** -20
sigma = u / np.sqrt(12)

def exact(t):
    return xi0 * np.cos(w * t) + v0 / w * np.sin(w * t)

# Leading truncation terms (w = 1), derived in the page:
lead = {
    # symplectic Euler: x_n = xi0 cos n th + (v0 - h xi0/2)/sqrt(1-h^2/4) sin n th
    "symplectic-euler": (1, np.max(np.abs(-0.5 * xi0 * np.sin(tj))) / L),
    # explicit Euler: |lambda|^n = (1+h^2)^(n/2) ~ 1 + h t / 2
    "explicit-euler": (1, np.max(np.abs(0.5 * tj * exact(tj))) / L),
    # Verlet: th = 2 asin(h/2) = h + h^3/24, B = v0 / sqrt(1 - h^2/4)
    "velocity-verlet": (2, np.max(np.abs(tj / 24 * (-xi0 * np.sin(tj) + v0 * np.cos(tj)) + v0 / 8 * np.sin(tj))) / L),
    # rk4: arg R(ih) = h - h^5/120 (|R| = 1 - h^6/144: higher order)
    "rk4": (4, np.max(np.abs(tj / 120 * (xi0 * np.sin(tj) - v0 * np.cos(tj)))) / L),
}

def map_matrix(method, h):
    if method == "symplectic-euler":
        return np.array([[1 - h * h, h], [-h, 1.0]])
    if method == "explicit-euler":
        return np.array([[1.0, h], [-h, 1.0]])
    if method == "velocity-verlet":
        return np.array([[1 - h * h / 2, h], [-h + h ** 3 / 4, 1 - h * h / 2]])
    if method == "rk4":
        A = np.array([[0.0, 1.0], [-1.0, 0.0]]) * h
        M = np.eye(2); P = np.eye(2)
        for k in range(1, 5):
            P = P @ A / k; M = M + P
        return M

def trunc_exact(method, k):
    """Max over outputs of the exact-arithmetic error of the method's map, / L."""
    h = OI / 2 ** k
    M = map_matrix(method, h)
    Mj = np.linalg.matrix_power(M, 2 ** k)
    z = np.array([xi0, v0]); err = 0.0
    for t in tj[1:]:
        z = Mj @ z
        err = max(err, abs(z[0] - exact(t)))
    return err / L

def kappa(nsamp=20000, steps_per_oi=256, seed=1):
    """E max_j |e(t_j)| / (sigma sqrt(T/(2h))) for e(t) = sum d_n cos(t - t_n)."""
    rng = np.random.default_rng(seed)
    h = OI / steps_per_oi
    n = 10 * steps_per_oi
    tn = h * np.arange(n)  # rounding at the end of step n -> time t_{n+1}; shift immaterial
    tn = tn + h
    out = np.empty((nsamp,))
    vals = []
    for b in range(0, nsamp, 1000):
        d = rng.uniform(-0.5, 0.5, size=(1000, n)) * np.sqrt(12)  # sd 1
        c = np.cumsum(d * np.cos(tn), axis=1); s = np.cumsum(d * np.sin(tn), axis=1)
        idx = np.arange(1, 11) * steps_per_oi - 1
        t = tj[1:]
        e = np.cos(t) * c[:, idx] + np.sin(t) * s[:, idx]   # sum d cos(t - t_n)
        vals.append(np.max(np.abs(e), axis=1) / np.sqrt(T / (2 * h)))
    v = np.concatenate(vals)
    return v.mean(), np.quantile(v, [0.1, 0.5, 0.9]), np.sqrt(np.mean(v**2))

if __name__ == "__main__":
    km, kq, krms = kappa()
    R = km * sigma / (L * np.sqrt(2))
    print(f"T = {T:.6f}, u = ulp(10.3) = {u:.4e}, sigma = u/sqrt12 = {sigma:.4e}")
    print(f"kappa = E max_j|e_j| / (sigma sqrt(T/2h)) = {km:.3f}; quantiles 10/50/90% = {kq.round(3)}")
    print(f"R = kappa sigma / (L sqrt 2) = {R:.4e}  (E_round = R sqrt(T/h) = R sqrt(n))")
    for m, (p, C) in lead.items():
        # check C against the exact map at small h
        k = 9 if p < 4 else 5
        h = OI / 2 ** k
        Cex = trunc_exact(m, k) / h ** p
        hs = (R * np.sqrt(T) / (2 * p * C)) ** (2 / (2 * p + 1))
        Es = (2 * p + 1) * C * hs ** p
        hx = (R * np.sqrt(T) / C) ** (2 / (2 * p + 1))
        print(f"{m:17s} p={p} C={C:.4f} (exact map at h={h:.2e}: {Cex:.4f})  h*={hs:.3e} (OI/2^{np.log2(OI/hs):.1f})"
              f"  E*={Es:.3e}  crossover h_x={hx:.3e}  E(h_x)={2*C*hx**p:.3e}")
