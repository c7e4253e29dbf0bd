#!/usr/bin/env python3
"""The peer of `loci render scenes/fig*.toml`: the paper's twelve figures drawn with numpy and
matplotlib from the same scene files and the same 1° sampling, one PNG each, at the scenes'
sizes. It is the yardstick of bench/versus_matplotlib.sh, not part of loci.

Requires Python ≥ 3.11 (tomllib), numpy ≥ 1.24 and matplotlib ≥ 3.6 (Debian 12:
python3-numpy, python3-matplotlib), matplotlib's Agg backend (no display).

    python3 bench/matplotlib_figures.py OUT_DIR SCENE.toml...

What it draws, as loci does: a surface panel, det D over the plane (colour-mapped, matplotlib's
`plot_surface` with its default of at most 50 × 50 quads) with its zero level, or the lengths
in one 3D plot; a contour panel, the level curves of one field (`contour` on the 1° grid, no
refinement). The kinematics are the paper's (eq. 3 and 9): L_i² = |A_i|² + |B_i|² − 2 A_iᵀ R B_i,
det D = det E · det D_ω with D_ω's rows 2 A_i × R B_i and det E = cos θ2 for xyz and zyx.
"""
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

# The paper's design (section 5), mm: A_i in the base frame, B_i in the platform frame.
BASE = np.array([[-30, -240, -360], [60, 210, -330], [-210, 30, 240]], float)
PLATFORM = np.array([[180, 30, 300], [-240, -30, 240], [30, -210, 360]], float)


def rotations(axis, angle):
    """Basic rotations about x, y or z by `angle` (radians, any shape): shape + (3, 3)."""
    c, s = np.cos(angle), np.sin(angle)
    one, zero = np.ones_like(angle), np.zeros_like(angle)
    rows = {
        0: [[one, zero, zero], [zero, c, -s], [zero, s, c]],
        1: [[c, zero, s], [zero, one, zero], [-s, zero, c]],
        2: [[c, -s, zero], [s, c, zero], [zero, zero, one]],
    }[axis]
    return np.moveaxis(np.array(rows), (0, 1), (-2, -1))


def sample(scene):
    """The plane's grid and every field on it: u, v (degrees) and a dict of 2D arrays."""
    plane = scene["plane"]
    fixed = {"theta1": 0, "theta2": 1, "theta3": 2}[plane["fixed"]]
    free = [k for k in range(3) if k != fixed]
    step = plane.get("step", 1)
    u = np.linspace(0, 360, int(round(360 / step)) + 1)
    v = np.linspace(0, 360, int(round(360 / step)) + 1)
    uu, vv = np.meshgrid(u, v)
    theta = [None, None, None]
    theta[fixed] = np.full_like(uu, plane["value"])
    theta[free[0]], theta[free[1]] = uu, vv
    t = [np.radians(x) for x in theta]
    rx, ry, rz = rotations(0, t[0]), rotations(1, t[1]), rotations(2, t[2])
    r = rx @ ry @ rz if scene.get("convention", "xyz") == "xyz" else rz @ ry @ rx
    rb = np.einsum("...ij,kj->...ki", r, PLATFORM)  # R B_k, shape (..., 3, 3)
    lengths = np.sqrt((BASE**2).sum(1) + (PLATFORM**2).sum(1) - 2 * np.einsum("kj,...kj->...k", BASE, rb))
    rows = 2 * np.cross(BASE, rb)  # rows of D_ω
    det_d_omega = np.einsum("...i,...i->...", rows[..., 0, :], np.cross(rows[..., 1, :], rows[..., 2, :]))
    fields = {
        "det_D": np.cos(t[1]) * det_d_omega,
        "L1": lengths[..., 0],
        "L2": lengths[..., 1],
        "L3": lengths[..., 2],
    }
    return u, v, fields, free


LABELS = {"det_D": "det D (mm⁶)", "L1": "L₁ (mm)", "L2": "L₂ (mm)", "L3": "L₃ (mm)"}
AXES = ["θ₁ (deg)", "θ₂ (deg)", "θ₃ (deg)"]


def draw(scene, out):
    u, v, fields, free = sample(scene)
    width, height = scene.get("size", [1000, 1400])
    panels = scene["panels"]
    fig = plt.figure(figsize=(width / 100, height / 100), dpi=100)
    grid = fig.add_gridspec(len(panels), 1, height_ratios=[p.get("height", 1) for p in panels])
    fig.suptitle(scene.get("title", ""))
    uu, vv = np.meshgrid(u, v)
    for k, panel in enumerate(panels):
        if panel["kind"] == "surface":
            ax = fig.add_subplot(grid[k], projection="3d")
            if panel["fields"] == ["det_D"]:
                z = fields["det_D"]
                top = np.abs(z).max()
                surface = ax.plot_surface(uu, vv, z, cmap="coolwarm", vmin=-top, vmax=top)
                ax.contour(uu, vv, z, levels=[0], colors="black", linewidths=1.5)
                fig.colorbar(surface, ax=ax, shrink=0.7, label=LABELS["det_D"])
                ax.set_zlabel(LABELS["det_D"])
            else:
                swatches = []
                for name, colour in zip(panel["fields"], ["tab:blue", "tab:orange", "tab:green"]):
                    ax.plot_surface(uu, vv, fields[name], color=colour)
                    swatches.append(Patch(color=colour, label=LABELS[name]))
                ax.set_zlabel("length (mm)")
                ax.legend(handles=swatches)  # (a 3D surface cannot be a legend entry)
        else:
            ax = fig.add_subplot(grid[k])
            name = panel["fields"][0]
            levels = panel.get("levels", [0])
            curves = ax.contour(uu, vv, fields[name], levels=levels, colors="tab:blue")
            ax.clabel(curves, fmt="%g")
            ax.set_aspect("equal")
            ax.set_title(f"{LABELS[name]} = " + ", ".join(f"{x:g}" for x in levels))
        ax.set_xlabel(AXES[free[0]])
        ax.set_ylabel(AXES[free[1]])
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main(argv):
    if len(argv) < 3:
        sys.exit("usage: matplotlib_figures.py OUT_DIR SCENE.toml...")
    os.makedirs(argv[1], exist_ok=True)
    for path in argv[2:]:
        with open(path, "rb") as f:
            scene = tomllib.load(f)
        draw(scene, os.path.join(argv[1], os.path.splitext(os.path.basename(path))[0] + ".png"))


if __name__ == "__main__":
    main(sys.argv)
