"""Run by pvbatch (tests/paraview_test.sh): opens a run's .xdmf in ParaView, goes to its last
frame, colours the points by pressure and saves a PNG. Usage: pvbatch paraview_render.py
RUN.xdmf OUT.png. Prints the point fields it found and the number of time steps."""
import sys

from paraview.simple import ColorBy, CreateView, GetAnimationScene, SaveScreenshot, Show, XDMFReader

xdmf, png = sys.argv[1], sys.argv[2]
reader = XDMFReader(FileNames=[xdmf])
reader.UpdatePipeline()
scene = GetAnimationScene()
scene.UpdateAnimationUsingDataTimeSteps()
scene.AnimationTime = reader.TimestepValues[-1]
view = CreateView("RenderView")
view.ViewSize = [800, 400]
view.UseColorPaletteForBackground = 0
view.Background = [1, 1, 1]
display = Show(reader, view)
display.SetRepresentationType("Points")
display.PointSize = 3
ColorBy(display, ("POINTS", "p"))
display.RescaleTransferFunctionToDataRange(True, False)
view.ResetCamera()
SaveScreenshot(png, view, ImageResolution=[800, 400])
print("paraview: fields", ",".join(sorted(reader.PointData.keys())), "steps", len(reader.TimestepValues))
