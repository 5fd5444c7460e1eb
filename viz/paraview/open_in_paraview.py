"""Opens this imrad output folder's result.vtm in ParaView with good defaults.

imrad writes this script into every output folder. Run it from ParaView or pvpython:
  paraview --script=open_in_paraview.py
  pvpython open_in_paraview.py [--array E_total] [--screenshot PATH] [--size WxH]

What it sets up:
- result.vtm with back faces culled, so a room is seen from outside through its walls;
- colour by E_total, or --array;
- the perceptual map "Inferno (matplotlib)";
- a legend titled with the unit ("E_total (lux)");
- a logarithmic scale when the brightest value is over 10 times the median lit value (sun
  patches in a room), as imrad view and imrad render choose.

--screenshot saves the view as a PNG and exits; otherwise, under pvpython, the view is
rendered once. The folder is the one this script lies in, or the current folder when ParaView
runs it without a file name.
"""
import os
import sys

from paraview import servermanager
from paraview import simple as pv

LOG_SCALE_ABOVE = 10.0  # max / the median of the positive values (as imrad view)
LOW_QUANTILE = 0.5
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
    """The median and the largest of the positive values of a point array over every block:
    a few specks near 0 (a corner under a table) do not count."""
    data = servermanager.Fetch(source)
    positive = []
    iterator = data.NewIterator()
    iterator.InitTraversal()
    while not iterator.IsDoneWithTraversal():
        values = iterator.GetCurrentDataObject().GetPointData().GetArray(array)
        if values is not None:
            for k in range(values.GetNumberOfTuples()):
                v = values.GetValue(k)
                if v > 0.0:
                    positive.append(v)
        iterator.GoToNextItem()
    if not positive:
        return (0.0, 1.0)
    positive.sort()
    return (positive[int(LOW_QUANTILE * (len(positive) - 1))], positive[-1])


def colour_by(display, source, array, allow_log=True):
    """Inferno on `array`, logarithmic when its top is over 10× its median lit value (`allow_log`).
    Returns the colour transfer function. (imrad_figures.py colours through this too.)"""
    display.Ambient, display.Diffuse = 1.0, 0.0  # the map's own colours, unshaded
    pv.ColorBy(display, ("POINTS", array))
    lut = pv.GetColorTransferFunction(array)
    lut.ApplyPreset("Inferno (matplotlib)", True)
    lo, hi = positive_range(source, array)
    if allow_log and lo > 0.0 and hi / lo > LOG_SCALE_ABOVE:
        # Four decades below the top, as imrad view's log scale.
        lut.RescaleTransferFunction(hi * 1e-4, hi)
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
