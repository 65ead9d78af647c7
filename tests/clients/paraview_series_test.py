"""ParaView opens the XDMF sidecar as the GUI does (OpenDataFile picks the reader) and shows the
particles: one vertex cell per particle, every frame's time step, and a rendered view in which the
body covers pixels. Run by ParaView's own pvpython (Debian's paraview and python3-paraview)."""
import os
import sys

import glasssim_client as gc

ctx = gc.Context()
from paraview import simple as pv  # noqa: E402 (the context checks the arguments first)
from paraview import servermanager  # noqa: E402

dump = ctx.run()
xdmf = str(dump.with_suffix(".xdmf"))
reader = pv.OpenDataFile(xdmf)
gc.check(reader is not None, f"ParaView found no reader for {xdmf}")
name = reader.GetXMLName()
times = list(reader.TimestepValues)
gc.check(len(times) == 5, f"{name} sees {len(times)} time steps, the tiny run dumps 5")

reader.UpdatePipeline(times[-1])
info = reader.GetDataInformation()
points, cells = info.GetNumberOfPoints(), info.GetNumberOfCells()
gc.check(points == 216, f"{name}: {points} points, the tiny body has 6^3 = 216 particles")
gc.check(cells == points, f"{name}: {cells} cells for {points} points (one vertex each expected)")
arrays = sorted(reader.PointData.keys())
for field in ("temperature", "density", "velocity"):
    gc.check(field in arrays, f"{name}: point field {field} missing (has {arrays})")

# The default view of the GUI: the Surface representation of vertex cells, as points.
view = pv.CreateRenderView()
view.ViewSize = [160, 120]
view.UseColorPaletteForBackground = 0
view.Background = [0, 0, 0]
view.OrientationAxesVisibility = 0
display = pv.Show(reader, view)
pv.ResetCamera(view)
pv.Render(view)
png = ctx.scratch / "paraview.png"
pv.SaveScreenshot(str(png), view, ImageResolution=[160, 120])

from vtkmodules.vtkIOImage import vtkPNGReader  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

png_reader = vtkPNGReader()
png_reader.SetFileName(str(png))
png_reader.Update()
pixels = vtk_to_numpy(png_reader.GetOutput().GetPointData().GetScalars())
lit = int((pixels[:, :3].max(axis=1) > 0).sum())
gc.check(lit > 0.02 * len(pixels),
         f"the {display.Representation} view of {name} lights {lit} of {len(pixels)} pixels")
print(f"ParaView {servermanager.vtkSMProxyManager.GetVersionMajor()}."
      f"{servermanager.vtkSMProxyManager.GetVersionMinor()}: {name} read {len(times)} steps of "
      f"{points} points / {cells} vertex cells, fields {arrays}; the {display.Representation} "
      f"view lights {lit} of {len(pixels)} pixels")
# Tearing down the GLX context under Xvfb fails ("GLXBadContext") after the test is over: leave
# without ParaView's exit handlers once the result is printed.
sys.stdout.flush()
os._exit(0)
