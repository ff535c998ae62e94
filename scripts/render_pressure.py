"""Render one frame of a sphwave run, particles coloured by pressure, to a PNG.

Run with ParaView's Python: pvpython scripts/render_pressure.py RUN_DIR [FRAME] [OUT.png]
FRAME is the frame index in vtk/particles.pvd (default: the last); the scenario must list
`pressure` among its VTK fields. The solids (vtk/geometry.vtp) are drawn translucent.
"""
import os
import sys

from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetAnimationScene, OpenDataFile,
                             Render, ResetCamera, SaveScreenshot, Show)

run = sys.argv[1] if len(sys.argv) > 1 else "runs/spheric_test1"
out = sys.argv[3] if len(sys.argv) > 3 else os.path.join(run, "pressure.png")

particles = OpenDataFile(os.path.join(run, "vtk", "particles.pvd"))
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
times = particles.TimestepValues or [0.0]
frame = int(sys.argv[2]) if len(sys.argv) > 2 else len(times) - 1
scene.AnimationTime = times[frame]

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [1600, 900]
shown = Show(particles, view)
shown.SetRepresentationType("Points")
shown.PointSize = 3
ColorBy(shown, ("POINTS", "pressure"))
shown.RescaleTransferFunctionToDataRange(True)
shown.SetScalarBarVisibility(view, True)

geometry = os.path.join(run, "vtk", "geometry.vtp")
if os.path.exists(geometry):
    solids = Show(OpenDataFile(geometry), view)
    solids.Opacity = 0.25

view.CameraPosition = [0.8, -1.6, 1.2]
view.CameraFocalPoint = [0.8, 0.3, 0.15]
view.CameraViewUp = [0.0, 0.0, 1.0]
ResetCamera()
Render(view)
SaveScreenshot(out, view)
print("wrote " + out + " (t = %g s)" % times[frame])
