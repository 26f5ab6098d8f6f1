#!/usr/bin/python3
"""The peer of `toptrace render SCENE --mp4`: the same animation made the way a physicist would
without toptrace — SciPy's solve_ivp for the Euler–Poisson equations, matplotlib's mplot3d for the
picture, FFMpegWriter (the ffmpeg binary, libx264) for the video.

  bench/peer/matplotlib_top.py SCENE.toml OUT.mp4 --size 1280x720 --fps 60 --duration 5

Reads the scene's cone, gravity and awakened start (psi_dot, theta_dot) so that the motion is the
same as toptrace's; draws a cone with coloured sectors spinning about its axis R3, the trace of the
tip of R3 on the unit sphere growing frame by frame, the sphere's latitude/longitude circles, the
lab axes and k, and the time — at the same size, fps and duration, x264 veryfast at CRF 18 as
toptrace does. Depth: mplot3d sorts whole artists by depth (no z-buffer), so the cone and the trace
overlap correctly only as far as that goes.
"""
import argparse
import math
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FFMpegWriter  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402


def rate(text):
    """'10 rev/s' or '0.2 rad/s' (or a plain number, rad/s) in rad/s."""
    if isinstance(text, (int, float)):
        return float(text)
    value, unit = text.split()
    return float(value) * {"rev/s": 2 * math.pi, "rad/s": 1.0}[unit]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("scene")
    ap.add_argument("out")
    ap.add_argument("--size", default="1280x720")
    ap.add_argument("--fps", type=float, default=60)
    ap.add_argument("--duration", type=float, default=5)
    args = ap.parse_args()
    width, height = (int(v) for v in args.size.split("x"))

    with open(args.scene, "rb") as f:
        scene = tomllib.load(f)
    cone = scene["body"]["cone"]
    m, h, r = cone["mass"], cone["height"], cone["radius"]
    g = scene["gravity"]["g"]
    psi_dot0 = rate(scene["initial"]["psi_dot"])
    theta_dot0 = rate(scene["initial"].get("theta_dot", 0.0))

    # The cone about its vertex (an17); upright start, k = e3; awakened Omega(0) (an10).
    I2, I3 = 0.6 * m * (r * r / 4 + h * h), 0.3 * m * r * r
    inertia = np.diag([I2, I2, I3])
    inertia_inv = np.linalg.inv(inertia)
    b = g * m * 0.75 * h
    k = np.array([0.0, 0.0, 1.0])
    z0 = np.array([0.0, 0.0, 1.0])
    phi_dot0 = I3 * psi_dot0 / (2 * I2 - I3)
    omega0 = np.array([theta_dot0, 0.0, psi_dot0 + phi_dot0])

    def rhs(_t, y):
        R = y[:9].reshape(3, 3)
        w = y[9:]
        w_dot = inertia_inv @ (np.cross(inertia @ w, w) + b * np.cross(R.T @ k, z0))  # (hb8)
        hat = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
        return np.concatenate([(R @ hat).ravel(), w_dot])  # (hb9)

    frames = round(args.duration * args.fps) + 1
    t_end = (frames - 1) / args.fps
    sol = solve_ivp(rhs, (0, t_end), np.concatenate([np.eye(3).ravel(), omega0]),
                    method="DOP853", rtol=1e-10, atol=1e-10, dense_output=True)
    # The trace: R3 every 2 ms (well under a degree on the sphere at these rates).
    t_fine = np.linspace(0, t_end, int(t_end / 0.002) + 1)
    Y = sol.sol(t_fine)
    R3 = Y[[2, 5, 8], :]  # third column of R: rows 0..2, column 2

    fig = plt.figure(figsize=(width / 100, height / 100), dpi=100)
    ax = fig.add_subplot(projection="3d")
    ax.set_box_aspect((1, 1, 1), zoom=1.5)
    ax.set_axis_off()
    ax.view_init(elev=20, azim=-60)
    lim = 1.1
    ax.set_xlim(-lim, lim), ax.set_ylim(-lim, lim), ax.set_zlim(-lim, lim)
    for lat in np.radians([-60, -30, 0, 30, 60]):  # sphere circles about k
        u = np.linspace(0, 2 * np.pi, 120)
        ax.plot(np.cos(lat) * np.cos(u), np.cos(lat) * np.sin(u), np.full_like(u, np.sin(lat)),
                color="0.8", lw=0.6)
    for lon in np.radians(np.arange(0, 180, 30)):
        v = np.linspace(0, 2 * np.pi, 120)
        ax.plot(np.cos(v) * np.cos(lon), np.cos(v) * np.sin(lon), np.sin(v), color="0.8", lw=0.6)
    for axis, name in zip(np.eye(3), ("e1", "e2", "e3")):
        ax.quiver(0, 0, 0, *(1.3 * axis), color="k", lw=1.2, arrow_length_ratio=0.08)
        ax.text(*(1.4 * axis), name)
    ax.quiver(1.2, 0, 0.6, 0, 0, 0.5, color="green", arrow_length_ratio=0.15)
    ax.text(1.2, 0, 1.15, "k")
    trace, = ax.plot([], [], [], color="tab:blue", lw=1.8)
    label = ax.text2D(0.02, 0.95, "", transform=ax.transAxes, family="monospace")

    # The cone in body axes: vertex at the origin, height 0.8, sectors fixed in the body.
    cone_h, cone_r = 0.8, 0.8 * r / h
    u = np.linspace(0, 2 * np.pi, 49)
    s = np.linspace(0, 1, 2)
    U, S = np.meshgrid(u, s)
    body_pts = np.stack([cone_r * S * np.cos(U), cone_r * S * np.sin(U), cone_h * S])
    colours = np.where((np.floor(U[:-1, :-1] / (np.pi / 4)) % 2) == 0, 0, 1)
    palette = np.array([[0.85, 0.45, 0.15, 1.0], [0.95, 0.9, 0.8, 1.0]])
    surface = None

    writer = FFMpegWriter(fps=args.fps, codec="libx264",
                          extra_args=["-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p"])
    with writer.saving(fig, args.out, dpi=100):
        for i in range(frames):
            t = i / args.fps
            R = sol.sol(t)[:9].reshape(3, 3)
            P = np.tensordot(R, body_pts, axes=1)
            if surface is not None:
                surface.remove()
            surface = ax.plot_surface(P[0], P[1], P[2], facecolors=palette[colours], shade=True,
                                      linewidth=0)
            n = np.searchsorted(t_fine, t, side="right")
            trace.set_data_3d(R3[0, :n], R3[1, :n], R3[2, :n])
            label.set_text(f"t = {t:6.3f} s")
            writer.grab_frame()


if __name__ == "__main__":
    main()
