"""Case test: rolling resistance contact_circle.  A sphere rolling without
slip on a floor, at its static overlap delta = m g / K, decelerates at
  a = M_r / (1.4 m r),  M_r = 3/8 alpha r_c m g,  r_c = sqrt(2 r delta - delta^2)
(a solid sphere, I = 2/5 m r^2).  Measured from a linear fit of vx(t) after
0.01 s; tolerance 3 %.  With alpha = 0 the speed must stay constant (< 1e-3 a).
usage: check_rolling.py EXE SCRATCH"""
import math
import sys

import demcase

exe, scratch = sys.argv[1], sys.argv[2]
r, K, g, alpha = 0.00125, 1000.0, 9.81, 0.7
m = demcase.sphere_mass(2 * r, 2450.0)
delta = m * g / K
rc = math.sqrt(2 * r * delta - delta ** 2)
a_exact = 0.375 * alpha * rc * m * g / (1.4 * m * r)


def deceleration(alpha_value, folder):
    demcase.run_liggghts(exe, folder, "rolling.in", {"alpha": alpha_value})
    rows = [row for row in demcase.read_table(folder + "/rolling.dat") if row[0] > 0.01]
    n = len(rows)
    mt = sum(row[0] for row in rows) / n
    mv = sum(row[1] for row in rows) / n
    slope = sum((row[0] - mt) * (row[1] - mv) for row in rows) / sum((row[0] - mt) ** 2 for row in rows)
    slip = max(abs(row[1] - row[2] * r) for row in rows)
    return -slope, slip


a_meas, slip = deceleration(alpha, scratch + "/a")
a_zero, _ = deceleration(0.0, scratch + "/z")
err = (a_meas - a_exact) / a_exact
print("alpha %.1f: deceleration %.5g m/s2, exact %.5g (err %+.2f %%), slip |v - w r| <= %.2e m/s; alpha 0: %.2e m/s2"
      % (alpha, a_meas, a_exact, 100 * err, slip, a_zero))
if abs(err) > 0.03 or abs(a_zero) > 1e-3 * a_exact:
    raise SystemExit("FAIL")
print("PASS")
