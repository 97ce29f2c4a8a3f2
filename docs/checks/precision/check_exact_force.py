# The spring's force in float: r = sqrt(x*x) (y = z = 0) and r - l are exact
# for every float x the mass reaches, so a = -(x - 10) exactly.
import numpy as np
lo, hi = np.float32(9.0), np.float32(11.0)
b = np.arange(lo.view(np.int32), hi.view(np.int32) + 1, dtype=np.int32).view(np.float32)
r = np.sqrt(b * b + np.float32(0) + np.float32(0))
print("floats in [9,11]:", b.size, " sqrt(x*x)==x:", bool(np.all(r == b)))
d = (r - np.float32(10)).astype(np.float64)
print("r-10 exact:", bool(np.all(d == b.astype(np.float64) - 10.0)))
print("ulp(10.3) =", np.spacing(np.float32(10.3)), "= 2^", np.log2(np.spacing(np.float32(10.3))))
print("fl(10.3)-10.3 =", float(np.float32(10.3)) - 10.3, " fl(0.4)-0.4 =", float(np.float32(0.4)) - 0.4)
