"""One frame of a 2D sphwave run as a PNG: fluid particles coloured by pressure, walls grey.

Needs numpy and matplotlib (no ParaView): reads a frame of vtk/particles_NNNNN.vtu as vtkio
writes it (zlib-compressed binary arrays); the scenario must list `velocity` and `pressure`
among its VTK fields. A particle whose velocity is exactly zero is drawn as wall.
  python3 scripts/render_2d_frame.py RUN/vtk/particles_00054.vtu OUT.png "title" [PMAX]
"""
import base64, re, struct, sys, zlib
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

def arrays(path):
    text = open(path).read()
    out = {}
    for m in re.finditer(r'<DataArray type="(\w+)" Name="(\w+)"(?: NumberOfComponents="(\d+)")? format="binary"[^>]*>([^<]*)</DataArray>', text):
        kind, name, comps, data = m.group(1), m.group(2), int(m.group(3) or 1), m.group(4).strip()
        raw = base64.b64decode(data)
        nblocks, = struct.unpack("<Q", raw[:8])
        header_len = 8 * (3 + nblocks)
        header = base64.b64decode(data[: 4 * ((header_len + 2) // 3)])[:header_len]
        sizes = struct.unpack(f"<{3 + nblocks}Q", header)[3:]
        body = base64.b64decode(data[4 * ((header_len + 2) // 3):])
        blob, at = b"", 0
        for s in sizes:
            blob += zlib.decompress(body[at:at + s]); at += s
        dtype = {"Float32": "<f4", "Float64": "<f8", "Int32": "<i4", "UInt8": "u1", "Int64": "<i8", "UInt32": "<u4", "UInt64": "<u8"}[kind]
        out[name] = np.frombuffer(blob, dtype=dtype).reshape(-1, comps) if comps > 1 else np.frombuffer(blob, dtype=dtype)
    return out, text

path, out_png, title = sys.argv[1], sys.argv[2], sys.argv[3]
a, text = arrays(path)
p, pr = a["Points"], a["pressure"]
x, z = p[:, 0], p[:, 2]
wall = np.all(a["velocity"] == 0.0, axis=1)
pmax = float(sys.argv[4]) if len(sys.argv) > 4 else 4000.0
fig, ax = plt.subplots(figsize=(10, 4.2), dpi=110)
ax.scatter(x[wall], z[wall], s=1.2, c="0.55", linewidths=0)
sc = ax.scatter(x[~wall], z[~wall], s=2.2, c=pr[~wall], cmap="viridis", vmin=0, vmax=pmax, linewidths=0)
ax.set_aspect("equal")
ax.set_xlabel("x [m]"); ax.set_ylabel("z [m]"); ax.set_title(title)
fig.colorbar(sc, ax=ax, label="pressure [Pa]", shrink=0.8)
fig.tight_layout(); fig.savefig(out_png)
