#!/usr/bin/env python3
"""Read a sphwave run's VTK output with the reference VTK library (PyPI `vtk` 9) and compare it
with what the solver held, as written by `tests/vtk_python_reader.rs` to expected.json.

Usage: check_frames.py VTK_DIR EXPECTED.json        exit 0 when everything matches, 1 otherwise.
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

import vtk
from vtk.util.numpy_support import vtk_to_numpy


def fail(msg):
    print("vtk reader check failed: " + msg, file=sys.stderr)
    sys.exit(1)


def main(vtk_dir, expected_path):
    with open(expected_path) as f:
        want = json.load(f)

    # The collection: every frame with its simulated time, in order.
    root = ET.parse(os.path.join(vtk_dir, "particles.pvd")).getroot()
    if root.get("type") != "Collection":
        fail("particles.pvd is not a Collection")
    sets = root.findall("./Collection/DataSet")
    times = [float(d.get("timestep")) for d in sets]
    if len(times) != len(want["times"]) or any(abs(a - b) > 1e-12 for a, b in zip(times, want["times"])):
        fail("frame times %r, expected %r" % (times, want["times"]))

    # The last frame: point count, field names, values.
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(vtk_dir, sets[-1].get("file")))
    reader.Update()
    grid = reader.GetOutput()
    if grid.GetNumberOfPoints() != want["points"]:
        fail("%d points, expected %d" % (grid.GetNumberOfPoints(), want["points"]))
    pd = grid.GetPointData()
    names = [pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())]
    if names != want["fields"]:
        fail("fields %r, expected %r" % (names, want["fields"]))
    pressure = vtk_to_numpy(pd.GetArray("pressure"))
    velocity = vtk_to_numpy(pd.GetArray("velocity"))
    points = vtk_to_numpy(grid.GetPoints().GetData())
    for i, p in want["pressure"]:
        if not math.isclose(float(pressure[i]), p, rel_tol=1e-6, abs_tol=1e-6):
            fail("pressure[%d] = %r, the solver held %r" % (i, float(pressure[i]), p))
    for i, v in want["velocity"]:
        for c in range(3):
            if not math.isclose(float(velocity[i][c]), v[c], rel_tol=1e-6, abs_tol=1e-9):
                fail("velocity[%d] = %r, the solver held %r" % (i, list(velocity[i]), v))
    for i, x in want["position"]:
        for c in range(3):
            if not math.isclose(float(points[i][c]), x[c], rel_tol=1e-6, abs_tol=1e-9):
                fail("point %d = %r, the solver held %r" % (i, list(points[i]), x))

    # The solids.
    geo = vtk.vtkXMLPolyDataReader()
    geo.SetFileName(os.path.join(vtk_dir, "geometry.vtp"))
    geo.Update()
    polys = geo.GetOutput().GetNumberOfPolys()
    if polys != want["polygons"]:
        fail("geometry has %d polygons, expected %d" % (polys, want["polygons"]))
    print("vtk %s read %d frames, %d points, fields %s, %d polygons: all as the solver held"
          % (vtk.vtkVersion.GetVTKVersion(), len(times), grid.GetNumberOfPoints(), names, polys))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[3], file=sys.stderr)
        sys.exit(2)
    main(sys.argv[1], sys.argv[2])
