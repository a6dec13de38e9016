#!/usr/bin/env python3
"""The phase portrait of the two-leg-stance model semisimple, with its
actuated coordinates frozen (thesis Fig. 3.12), drawn with matplotlib.

    PYTHONPATH=build/python python3 examples/python/semisimple_phase_portrait.py [out.png]

Arrows: the vector field (s', s'') normalised to one length on the plot;
curves: the trajectories through the starts around the equilibrium (its
separatrices among them); dots: the equilibria.
"""

import sys

import matplotlib

matplotlib.use("Agg")  # a file, no window
import matplotlib.pyplot as plt
import numpy as np

import tripodyn


def main(out):
    m = tripodyn.models.semisimple()
    frozen = [0.0, np.pi / 6]  # theta1c, theta2c (the passive tilt phi0 is s)
    pp = m.phase_portrait(frozen=frozen, grid=(25, 19))

    fig, ax = plt.subplots(figsize=(8, 5.5))
    s, rate = np.meshgrid(pp.field.s, pp.field.rate, indexing="ij")
    ds, dr = rate / np.ptp(pp.field.s), pp.field.accel / np.ptp(pp.field.rate)  # in plot units
    norm = np.hypot(ds, dr)
    norm[norm == 0] = 1
    ax.quiver(s, rate, ds / norm, dr / norm, color="0.6", angles="xy", scale=35, width=0.002)
    for tr in pp.trajectories:
        ax.plot(np.concatenate([tr.backward_s[::-1], tr.s]), np.concatenate([tr.backward_rate[::-1], tr.rate]),
                lw=1.2)
    for e in pp.equilibria:
        ax.plot(e.s, 0, "ko")
        ax.annotate(f"{e.type} s = {e.s:.3f}", (e.s, 0), textcoords="offset points", xytext=(6, 6))
    ax.set_xlim(*pp.range)
    ax.set_ylim(*pp.rate_range)
    ax.set_xlabel(f"{pp.passive} (rad)")
    ax.set_ylabel(f"d{pp.passive}/dt (rad/s)")
    ax.set_title(f"semisimple, {', '.join(f'{n} = {v:.3g}' for n, v in zip(m.coordinate_names[1:], frozen))} frozen")
    ax.grid(True, lw=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=100)
    print(f"wrote {out}: {len(pp.equilibria)} equilibria, {len(pp.trajectories)} trajectories")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "semisimple_phase_portrait.png")
