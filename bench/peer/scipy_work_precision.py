#!/usr/bin/python3
"""SciPy's DOP853 on the problem work_precision prints: the same equations (hb8, hb9), the same
start, scored against the same closed form (an23). Reads that JSON on stdin, prints the runs as
JSON: {"runs": [{"method": "scipy DOP853", "setting": "rtol=atol=1e-8", "error", "rhs", "ms"}]}.
"""
import json
import statistics
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp


def main():
    p = json.load(sys.stdin)["problem"]
    inertia = np.array(p["inertia"])
    inertia_inv = np.linalg.inv(inertia)
    b, z0, k = p["b"], np.array(p["z0"]), np.array(p["k"])
    r_exact = np.array(p["R_exact"])

    def rhs(_t, y):
        # y: R column-major (9 numbers), then Omega (3), as toptrace packs it.
        R = y[:9].reshape(3, 3, order="F")
        w = y[9:]
        # (hb8): I dOmega/dt = [I Omega, Omega] + b [R^T k, z(0)]
        w_dot = inertia_inv @ (np.cross(inertia @ w, w) + b * np.cross(R.T @ k, z0))
        # (hb9): dR/dt = R [Omega]x
        hat = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
        return np.concatenate([(R @ hat).reshape(9, order="F"), w_dot])

    y0 = np.concatenate([np.array(p["R0"]).reshape(9, order="F"), np.array(p["omega0"])])
    runs = []
    for e in range(4, 14):
        tol = 10.0 ** -e
        times = []
        for _ in range(3):
            t0 = time.perf_counter()
            sol = solve_ivp(rhs, (0.0, p["t"]), y0, method="DOP853", rtol=tol, atol=tol)
            times.append(1e3 * (time.perf_counter() - t0))
        R = sol.y[:9, -1].reshape(3, 3, order="F")
        runs.append({"method": "scipy DOP853", "setting": f"rtol=atol=1e-{e}",
                     "error": float(np.abs(R - r_exact).max()), "rhs": int(sol.nfev),
                     "ms": statistics.median(times)})
    json.dump({"runs": runs}, sys.stdout, indent=1)


if __name__ == "__main__":
    main()
