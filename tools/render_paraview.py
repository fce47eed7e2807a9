"""Renders a fiberdem triaxial result with ParaView: opens the XDMF file written beside the
HDF5 result, draws every fiber as a tube of its real radius (Tube filter, radius from the
"radius" point attribute) and the six walls as translucent outlines, and saves a PNG.

This is also the check that the XDMF file opens in a real ParaView: the script fails (exit
status 1) when the reader finds no points, no polylines or no "radius" array.

usage (pvpython, installed by scripts/install-paraview):
  pvpython tools/render_paraview.py RESULT.xdmf -o PICTURE.png
      [--snapshot K] [--size 1200 900] [--color-by height|none]

Display: Debian 12's ParaView 5.11 opens X display :0 whatever DISPLAY says (measured with
strace: it connects to /tmp/.X11-unix/X0, so `xvfb-run`, which picks another number and
sets an auth file, aborts with "bad X server connection"), and it connects more than once,
so the server must not reset when the first connection closes (Xvfb's default; the second
connection then fails now and then). When no X server is on :0 the script therefore starts
its own `Xvfb :0 -ac -noreset` for the render and stops it afterwards.
"""
import argparse
import atexit
import os
import shutil
import socket
import subprocess
import sys
import time

from paraview import simple as pv  # noqa: E402  (pvpython only)


def parse():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("xdmf", help="the .xdmf file beside a triaxial result")
    ap.add_argument("-o", "--output", required=True, help="PNG to write")
    ap.add_argument("--snapshot", type=int, default=None,
                    help="snapshot index (time step of the series); default: the last")
    ap.add_argument("--size", type=int, nargs=2, default=[1200, 900], metavar=("W", "H"))
    ap.add_argument("--color-by", choices=["height", "none"], default="height",
                    help="colour the fibers by their height z (default) or plain")
    return ap.parse_args()


def ensure_display(size):
    """An X server on :0 for the render window: the one there, or a private Xvfb."""
    if os.path.exists("/tmp/.X11-unix/X0"):
        os.environ["DISPLAY"] = ":0"
        return
    xvfb = shutil.which("Xvfb")
    if xvfb is None:
        sys.exit("render_paraview: no X server on :0 and no Xvfb (scripts/install-paraview)")
    proc = subprocess.Popen([xvfb, ":0", "-screen", "0", "{}x{}x24".format(size[0] + 64, size[1] + 64),
                             "-ac", "-noreset", "-nolisten", "tcp"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    atexit.register(proc.terminate)
    for _ in range(200):  # up to 20 s until the server accepts connections
        try:
            with socket.socket(socket.AF_UNIX, socket.SOCK_STREAM) as probe:
                probe.connect("/tmp/.X11-unix/X0")
            break
        except OSError:
            time.sleep(0.1)
    time.sleep(1.0)  # a loaded machine: let the server finish its start-up
    os.environ["DISPLAY"] = ":0"


def main():
    args = parse()
    ensure_display(args.size)
    # Xdmf3ReaderT reads the two temporal collections of the domain (fibers: polylines,
    # walls: quadrilaterals) as time steps, each grid a block of a multiblock data set.
    reader = pv.Xdmf3ReaderT(FileName=[args.xdmf])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues) if reader.TimestepValues else [0.0]
    if isinstance(reader.TimestepValues, float):
        times = [reader.TimestepValues]
    index = len(times) - 1 if args.snapshot is None else args.snapshot
    if not 0 <= index < len(times):
        sys.exit("render_paraview: snapshot {} not in 0..{}".format(index, len(times) - 1))
    t = times[index]
    reader.UpdatePipeline(t)

    # The blocks are unnamed, in the order io/xdmf_writer.cpp writes the grids: fibers
    # first, walls second. Each is merged on its own (merging both would drop the radius
    # array, which only the fibers have).
    fibers = pv.MergeBlocks(Input=pv.ExtractBlock(Input=reader, Selectors=["/Root/Block0"]))
    walls = pv.MergeBlocks(Input=pv.ExtractBlock(Input=reader, Selectors=["/Root/Block1"]))
    fibers.UpdatePipeline(t)
    walls.UpdatePipeline(t)
    info = fibers.GetDataInformation()
    points, cells = info.GetNumberOfPoints(), info.GetNumberOfCells()
    # Read back the extracted fibers themselves (pvpython runs the pipeline in-process).
    data = pv.servermanager.Fetch(fibers)
    point_data = data.GetPointData()
    arrays = [point_data.GetArrayName(k) for k in range(point_data.GetNumberOfArrays())]
    print("render_paraview: {} time steps; snapshot {} (t = {:.6g} s): {} fiber points, "
          "{} polylines, point arrays {}; walls {} cells".format(
              len(times), index, t, points, cells, arrays, walls.GetDataInformation().GetNumberOfCells()))
    if points == 0 or cells == 0 or "radius" not in arrays:
        sys.exit("render_paraview: the XDMF file has no fiber polylines with a radius array")

    # Tube of the real radius: the radius array scales the tube (Vary Radius by absolute
    # scalar, scale factor 1 -> radius = the array value in metres).
    tube = pv.Tube(Input=pv.ExtractSurface(Input=fibers))  # Tube wants polydata
    tube.Scalars = ["POINTS", "radius"]
    tube.VaryRadius = "By Absolute Scalar"
    tube.RadiusFactor = 1.0
    tube.Radius = 1.0  # with By Absolute Scalar the radius is scalar * 1
    tube.NumberofSides = 16
    tube.Capping = 1

    view = pv.CreateView("RenderView")
    view.ViewSize = args.size
    view.Background = [1.0, 1.0, 1.0]
    view.OrientationAxesVisibility = 0
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass

    tube_show = pv.Show(tube, view)
    if args.color_by == "height":
        elevation = pv.Calculator(Input=tube)
        elevation.ResultArrayName = "height"
        elevation.Function = "coordsZ"
        pv.Hide(tube, view)
        tube_show = pv.Show(elevation, view)
        pv.ColorBy(tube_show, ("POINTS", "height"))
        lut = pv.GetColorTransferFunction("height")
        lut.ApplyPreset("Viridis (matplotlib)", True)
        tube_show.RescaleTransferFunctionToDataRange(True, False)
    else:
        tube_show.ColorArrayName = ["POINTS", ""]  # solid colour
        tube_show.DiffuseColor = [0.8, 0.35, 0.2]

    wall_surface = pv.ExtractSurface(Input=walls)
    wall_show = pv.Show(wall_surface, view)
    wall_show.ColorArrayName = ["POINTS", ""]  # solid colour
    wall_show.DiffuseColor = [0.55, 0.65, 0.8]
    wall_show.Opacity = 0.12
    edges = pv.ExtractEdges(Input=wall_surface)
    edge_show = pv.Show(edges, view)
    edge_show.ColorArrayName = ["POINTS", ""]  # solid colour
    edge_show.DiffuseColor = [0.1, 0.1, 0.3]
    edge_show.LineWidth = 2.0

    view.ViewTime = t
    view.CameraPosition = [1.0, -2.2, 1.2]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    cam = view.GetActiveCamera()
    cam.Zoom(1.15)
    pv.Render(view)
    pv.SaveScreenshot(args.output, view, ImageResolution=args.size)
    print("render_paraview: wrote {}".format(args.output))


if __name__ == "__main__":
    main()
