"""What the flow brings to Test 1's column at impact, read from a run's VTK frames.

    python3 scripts/impact_front.py FRAME_TIME RUN_DIR [RUN_DIR ...]

For each run, at the frame nearest FRAME_TIME [s]: the water's profile along a strip beside the
column's path (y 0.10-0.20 m, clear of its wake), in 4 cm bins of x from 0.50 to 0.98 m: the
height of the surface (98th percentile of the particles' z) and the mean x velocity of the
bottom (z < 2 cm) and of the top third; then the largest x-momentum flux of a bin upstream of
the column's face, the integral of rho u^2 over the depth (from the particles' masses,
rho dp^3 each) times the column's width w: the force of that water brought to rest against
the face. A second table gives the pressure on the column's upstream face (its boundary
particles within one spacing of the face, below 0.16 m) beside rho c0 u, the water-hammer
pressure of a front of speed u (the fastest top speed of the bins upstream) meeting the face.
Markdown on stdout.

Needs `numpy` and `vtk` (pip install numpy vtk). The scenario must write the fields velocity and
body (`output { vtk { fields = [velocity, ..., body] } }`).
"""
import json
import os
import sys
import xml.etree.ElementTree as ElementTree

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

RHO = 1000.0
COLUMN_X = 0.90
COLUMN_WIDTH = 0.12
BINS = np.arange(0.50, 0.98, 0.04)


def frame_near(run, t):
    """(time, path) of the frame in vtk/particles.pvd nearest t."""
    pvd = os.path.join(run, "vtk", "particles.pvd")
    frames = [(float(d.get("timestep")), os.path.join(run, "vtk", d.get("file")))
              for d in ElementTree.parse(pvd).getroot().iter("DataSet")]
    return min(frames, key=lambda f: abs(f[0] - t))


def particles(path):
    """Positions, velocities, pressures (None without the field) and bodies of a frame."""
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    data = grid.GetPointData()
    pressure = data.GetArray("pressure")
    return (vtk_to_numpy(grid.GetPoints().GetData()), vtk_to_numpy(data.GetArray("velocity")),
            None if pressure is None else vtk_to_numpy(pressure), vtk_to_numpy(data.GetArray("body")))


def main():
    t, runs = float(sys.argv[1]), sys.argv[2:]
    print(f"Surface height h [m] and x velocity bottom / top [m/s] beside the column's path, "
          f"frame nearest t = {t} s:\n")
    print("| run | t [s] | " + " | ".join(f"x {b:.2f}" for b in BINS) + " | (int rho u^2 dz) w [N] |")
    print("|---|---:|" + "---:|" * len(BINS) + "---:|")
    faces = []
    for run in runs:
        time, path = frame_near(run, t)
        x, v, p, body = particles(path)
        manifest = json.load(open(os.path.join(run, "manifest.json")))
        spacing = manifest["spacing_m"]
        face = ((body >= 0) & (x[:, 0] > COLUMN_X - 0.001) & (x[:, 0] < COLUMN_X + spacing)
                & (x[:, 1] > 0.25) & (x[:, 1] < 0.37) & (x[:, 2] < 0.16))
        fluid = body == -1  # fluid particles belong to no body
        x, v = x[fluid], v[fluid]
        mass = RHO * spacing**3
        strip_width = 0.10
        strip = (x[:, 1] > 0.10) & (x[:, 1] < 0.10 + strip_width)
        cells, flux, front_speed = [], 0.0, 0.0
        for b in BINS:
            s = strip & (x[:, 0] >= b) & (x[:, 0] < b + 0.04)
            if not s.any():
                cells.append("-")
                continue
            z, u = x[s, 2], v[s, 0]
            h = np.percentile(z, 98)
            bottom = u[z < 0.02].mean() if (z < 0.02).any() else float("nan")
            top = u[z > 2.0 / 3.0 * h].mean()
            cells.append(f"{h:.3f} ({bottom:.1f} / {top:.1f})")
            if b + 0.04 <= COLUMN_X:
                front_speed = max(front_speed, top)
                momentum_flux = mass * np.sum(np.maximum(u, 0.0) ** 2) / (0.04 * strip_width)
                flux = max(flux, momentum_flux * COLUMN_WIDTH)
        name = os.path.basename(os.path.normpath(run))
        print(f"| {name} | {time:.3f} | " + " | ".join(cells) + f" | {flux:.0f} |")
        if p is not None and face.any():
            hammer = RHO * manifest["sound_speed_m_per_s"] * front_speed
            faces.append(f"| {name} | {time:.3f} | {p[face].mean() / 1e3:.1f} | {p[face].max() / 1e3:.1f} | "
                         f"{hammer / 1e3:.1f} | {RHO * front_speed**2 / 1e3:.1f} |")
    if faces:
        print("\nPressure on the column's upstream face below 0.16 m [kPa], same frames:\n")
        print("| run | t [s] | mean | max | rho c0 u | rho u^2 |")
        print("|---|---:|---:|---:|---:|---:|")
        print("\n".join(faces))


if __name__ == "__main__":
    main()
