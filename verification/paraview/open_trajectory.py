"""Opens a trajectory's XDMF sidecar in ParaView as a user would, and checks it.

    pvbatch open_trajectory.py TRAJ.xdmf PARTICLES FRAMES X Y Z OUT.png

Loads TRAJ.xdmf with ParaView's "XDMF Reader" (the sidecar is XDMF 2; the
Xdmf3 readers of ParaView 5.11 find no points in its HyperSlab items), checks
that it finds PARTICLES points and FRAMES time steps (the numbers the caller
read from TRAJ.h5), goes to the last time step, checks that its first point
is at (X, Y, Z) (the last frame's row, not another), renders the points
coloured by kind offscreen to OUT.png and checks that the picture is not
blank. Exit status 0 when every check holds, 1 with a sentence on stderr
otherwise. Driven by check_open.py (CTest paraview.opens_trajectory).
"""
import sys

from paraview import simple as pv
from paraview import servermanager as sm
from vtkmodules.vtkIOImage import vtkPNGReader
from vtkmodules.util.numpy_support import vtk_to_numpy

BACKGROUND = [1.0, 1.0, 1.0]
# Points of the last frame must cover at least this many pixels besides the
# background, and the picture must hold at least this many distinct colours
# (background, kinds, shading): a blank or single-colour image fails.
MIN_FOREGROUND_PIXELS = 50
MIN_COLOURS = 3


def fail(message):
    sys.stderr.write("open_trajectory.py: " + message + "\n")
    sys.exit(1)


def main(argv):
    if len(argv) != 8:
        fail("usage: pvbatch open_trajectory.py TRAJ.xdmf PARTICLES FRAMES X Y Z OUT.png")
    xdmf, particles, frames, png = argv[1], int(argv[2]), int(argv[3]), argv[7]
    first = [float(c) for c in argv[4:7]]

    reader = pv.XDMFReader(registrationName="trajectory", FileNames=[xdmf])
    reader.PointArrayStatus = ["radius", "kind", "material", "id", "velocity",
                               "angular_velocity"]
    times = list(reader.TimestepValues or [])
    if len(times) != frames:
        fail("{} has {} time steps, but the trajectory holds {} frames.".format(
            xdmf, len(times), frames))
    reader.UpdatePipeline(times[-1])
    data = sm.Fetch(reader)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    if data.GetNumberOfPoints() != particles:
        fail("{}'s last time step has {} points, but the trajectory holds {} particles.".format(
            xdmf, data.GetNumberOfPoints(), particles))
    at = data.GetPoint(0)
    if max(abs(a - b) for a, b in zip(at, first)) > 1e-12 * max(1.0, max(abs(c) for c in first)):
        fail("{}'s last time step puts point 0 at {}, but the trajectory's last frame has {}.".format(
            xdmf, list(at), first))
    for name in ("radius", "kind", "material", "velocity", "angular_velocity"):
        if data.GetPointData().GetArray(name) is None:
            fail("{} has no point attribute '{}'.".format(xdmf, name))

    view = pv.CreateView("RenderView")
    view.ViewSize = [480, 320]
    view.UseColorPaletteForBackground = 0  # else 5.11 ignores Background
    view.Background = BACKGROUND
    view.OrientationAxesVisibility = 0
    view.ViewTime = times[-1]
    display = pv.Show(reader, view)
    display.SetRepresentationType("Points")
    display.PointSize = 24
    display.RenderPointsAsSpheres = 1
    pv.ColorBy(display, ("POINTS", "kind"))
    display.RescaleTransferFunctionToDataRange(True, False)
    view.ResetCamera()
    pv.Render(view)
    pv.SaveScreenshot(png, view, ImageResolution=[480, 320])
    check_not_blank(png)
    print("open_trajectory.py: {} points, {} time steps, last t = {} s; {} written".format(
        particles, frames, times[-1], png))


def check_not_blank(png):
    r = vtkPNGReader()
    r.SetFileName(png)
    r.Update()
    pixels = [tuple(p) for p in vtk_to_numpy(r.GetOutput().GetPointData().GetScalars())[:, :3].tolist()]
    counts = {}
    for p in pixels:
        counts[p] = counts.get(p, 0) + 1
    # The most common colour is the background, whatever the palette made it.
    foreground = len(pixels) - max(counts.values())
    colours = len(counts)
    if foreground < MIN_FOREGROUND_PIXELS or colours < MIN_COLOURS:
        fail("{} looks blank: {} pixels differ from the background, {} distinct colours "
             "(at least {} and {} expected).".format(
                 png, foreground, colours, MIN_FOREGROUND_PIXELS, MIN_COLOURS))


if __name__ == "__main__":
    main(sys.argv)
