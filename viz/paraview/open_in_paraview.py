"""Opens this imrad output folder's result.vtm in ParaView with good defaults.

imrad writes this script into every output folder. Run it from ParaView or pvpython:
  paraview --script=open_in_paraview.py
  pvpython open_in_paraview.py [--array E_total] [--screenshot PATH] [--size WxH]

What it sets up:
- result.vtm with back faces culled, so a room is seen from outside through its walls;
- colour by E_total, or --array;
- the perceptual map "Inferno (matplotlib)";
- a legend titled with the unit ("E_total (lux)");
- a logarithmic scale when the values span more than 100:1 (sun patches beside shade).

--screenshot saves the view as a PNG and exits; otherwise, under pvpython, the view is
rendered once. The folder is the one this script lies in, or the current folder when ParaView
runs it without a file name.
"""
import math
import os
import sys

from paraview import servermanager
from paraview import simple as pv

LOG_SCALE_ABOVE = 100.0  # max / min of the positive values
UNITS = {"L_cd_m2": "cd/m²", "residue_lm": "lm", "area_m2": "m²"}


def here():
    try:
        return os.path.dirname(os.path.abspath(__file__))
    except NameError:  # paraview --script runs the text without a file name
        return os.getcwd()


def options(argv):
    opts = {"array": "E_total", "screenshot": None, "size": [1600, 1000]}
    i = 0
    while i < len(argv):
        key = argv[i]
        if key in ("--array", "--screenshot", "--size") and i + 1 < len(argv):
            value = argv[i + 1]
            if key == "--size":
                opts["size"] = [int(v) for v in value.lower().split("x")]
            else:
                opts[key[2:]] = value
            i += 2
        else:
            raise SystemExit(f"open_in_paraview: unexpected argument {key!r} (see its docstring)")
    return opts


def unit_of(array):
    if array in UNITS:
        return UNITS[array]
    return "lux" if array.startswith("E_") else ""


def positive_range(source, array):
    """Smallest positive and largest value of a point array over every block."""
    data = servermanager.Fetch(source)
    lo, hi = math.inf, 0.0
    iterator = data.NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        values = iterator.GetCurrentDataObject().GetPointData().GetArray(array)
        if values is not None:
            for k in range(values.GetNumberOfTuples()):
                v = values.GetValue(k)
                if v > 0.0:
                    lo, hi = min(lo, v), max(hi, v)
        iterator.GoToNextItem()
    return (lo, hi) if hi > 0.0 else (0.0, 1.0)


def colour_by(display, source, array, allow_log=True):
    """Inferno on `array`, logarithmic when its lit values span over 100:1 (`allow_log`).
    Returns the colour transfer function. (imrad_figures.py colours through this too.)"""
    display.Ambient, display.Diffuse = 1.0, 0.0  # the map's own colours, unshaded
    pv.ColorBy(display, ("POINTS", array))
    lut = pv.GetColorTransferFunction(array)
    lut.ApplyPreset("Inferno (matplotlib)", True)
    lo, hi = positive_range(source, array)
    if allow_log and lo > 0.0 and hi / lo > LOG_SCALE_ABOVE:
        # A log scale needs a positive minimum: the smallest lit value, at most 1e-3 of the top.
        lut.RescaleTransferFunction(max(lo, hi * 1e-3), hi)
        lut.UseLogScale = 1
    else:
        lut.UseLogScale = 0
        lut.RescaleTransferFunction(0.0, hi)
    return lut


def main(argv):
    opts = options(argv)
    folder = here()
    path = os.path.join(folder, "result.vtm")
    if not os.path.isfile(path):
        raise SystemExit(f"open_in_paraview: no result.vtm in {folder}")
    result = pv.XMLMultiBlockDataReader(registrationName="result.vtm", FileName=[path])
    result.UpdatePipeline()
    array = opts["array"]
    view = pv.GetActiveViewOrCreate("RenderView")
    display = pv.Show(result, view)
    display.BackfaceRepresentation = "Cull Backface"
    lut = colour_by(display, result, array)
    display.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    unit = unit_of(array)
    bar.Title = f"{array} ({unit})" if unit else array
    bar.ComponentTitle = ""
    bar.TitleFontSize, bar.LabelFontSize = 16, 14
    bar.ScalarBarLength = 0.5
    view.CameraPosition = [1.0, -1.5, 1.2]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    pv.ResetCamera(view)
    pv.Render(view)
    if opts["screenshot"]:
        pv.SaveScreenshot(opts["screenshot"], view, ImageResolution=opts["size"])
        print("open_in_paraview: wrote " + opts["screenshot"])
        scale = "log" if lut.UseLogScale else "linear"
        print(f"open_in_paraview: {bar.Title}, {scale} scale")
        pv.Delete(view)  # before exit: an open view makes pvpython exit 1 on a GLX error
        del view
        sys.exit(0)


# Run as a script (pvpython, paraview --script), not when imported (imrad_figures.py). Options
# only when run as `pvpython open_in_paraview.py ...`: the ParaView GUI's arguments are not its.
if __name__ != "open_in_paraview":
    main(sys.argv[1:] if sys.argv and sys.argv[0].endswith("open_in_paraview.py") else [])
