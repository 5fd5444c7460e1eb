#!/usr/bin/env pvpython
"""The standard figures of an imrad output folder, drawn with ParaView (pvpython).

Usage:
  pvpython imrad_figures.py OUTDIR [--layer LAYER] [-o FIGDIR] [--size WxH] [--step N]

Writes into FIGDIR (default OUTDIR/figures):
  e_total.png                  the converged solution (result.vtm, or step N of solve.pvd)
                               coloured by E_total (lux)
  mesh_<LAYER>.png             the interaction mesh of LAYER (interaction_meshes.vtm): its
                               leaves as lines over E_<LAYER> (lux)
  share_<LAYER>.png            LAYER's share of E_total in percent on every surface
  per_layer_contribution.csv   layer, flux_lm (the integral of E_<layer> over every surface),
                               share_percent of the integral of E_total
LAYER defaults to the emitting layer with the most flux. Surfaces are one-sided (SPEC.md §1):
back faces are culled and lighting is off, as `imrad view` draws them; the camera is the
viewer's `fit` preset (30 degrees round from -y, 35 degrees up).
Needs pvpython (ParaView 5.10 or newer); docs/user/paraview.md explains each step by hand.
"""
import math
import os
import sys
import xml.etree.ElementTree as ElementTree

from paraview import servermanager
from paraview import simple as pv

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import open_in_paraview  # noqa: E402  (beside this script: the colouring both use)


def parse_args(argv):
    options = {"layer": None, "out": None, "size": "1600x1000", "step": None}
    positional = []
    i = 0
    while i < len(argv):
        a = argv[i]
        if a in ("--layer", "-o", "--out", "--size", "--step") and i + 1 < len(argv):
            key = {"-o": "out", "--out": "out"}.get(a, a[2:])
            options[key] = argv[i + 1]
            i += 2
        elif a.startswith("-"):
            raise SystemExit(f"imrad_figures: unknown option {a}\n{__doc__}")
        else:
            positional.append(a)
            i += 1
    if len(positional) != 1:
        raise SystemExit(__doc__)
    options["folder"] = positional[0]
    options["out"] = options["out"] or os.path.join(positional[0], "figures")
    w, _, h = options["size"].lower().partition("x")
    options["size"] = [int(w), int(h)]
    return options


def result_file(folder, step):
    """result.vtm, or the .vtm of step N (0-based) of solve.pvd."""
    if step is None:
        return os.path.join(folder, "result.vtm")
    steps = [d.get("file") for d in
             ElementTree.parse(os.path.join(folder, "solve.pvd")).getroot().iter("DataSet")]
    index = int(step)
    if not 0 <= index < len(steps):
        raise SystemExit(f"imrad_figures: --step {step}: solve.pvd has steps 0..{len(steps) - 1}")
    return os.path.join(folder, steps[index])


def integrals(source):
    """Point arrays integrated over every surface (IntegrateVariables): {name: value}."""
    integrate = pv.IntegrateVariables(Input=source)
    data = servermanager.Fetch(integrate)
    points = data.GetPointData()
    values = {points.GetArrayName(j): points.GetArray(j).GetValue(0)
              for j in range(points.GetNumberOfArrays())}
    pv.Delete(integrate)
    return values


def fit_camera(view, bounds):
    """The viewer's `fit` preset: looking at the centre from 30 degrees round from -y, 35 up."""
    centre = [(bounds[2 * k] + bounds[2 * k + 1]) / 2 for k in range(3)]
    round_rad, up_rad = math.radians(30.0), math.radians(35.0)
    direction = [math.sin(round_rad) * math.cos(up_rad), -math.cos(round_rad) * math.cos(up_rad),
                 math.sin(up_rad)]
    radius = 0.5 * math.sqrt(sum((bounds[2 * k + 1] - bounds[2 * k]) ** 2 for k in range(3)))
    view.CameraFocalPoint = centre
    view.CameraPosition = [c + 4.0 * radius * d for c, d in zip(centre, direction)]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.CameraViewAngle = 30.0
    pv.ResetCamera(view)  # keeps the direction, fits the distance


def new_view(size):
    view = pv.CreateView("RenderView")
    view.ViewSize = size
    view.OrientationAxesVisibility = 0
    if hasattr(view, "UseColorPaletteForBackground"):
        view.UseColorPaletteForBackground = 0
    view.Background = [1.0, 1.0, 1.0]
    return view


def show_coloured(source, view, array, title, unit, allow_log=True):
    """Coloured as open_in_paraview.py colours (Inferno, logarithmic above 100:1 when
    `allow_log`), a legend titled with the unit."""
    display = pv.Show(source, view)
    display.BackfaceRepresentation = "Cull Backface"
    lut = open_in_paraview.colour_by(display, source, array, allow_log)
    display.SetScalarBarVisibility(view, True)
    bar = pv.GetScalarBar(lut, view)
    bar.Title, bar.ComponentTitle = f"{title} ({unit})", ""
    bar.TitleColor = bar.LabelColor = [0.0, 0.0, 0.0]
    return display


def save(view, source, path, size):
    fit_camera(view, source.GetDataInformation().GetBounds())
    pv.Render(view)
    pv.SaveScreenshot(path, view, ImageResolution=size)
    print("imrad_figures: wrote " + path)


def extract_block(source, name):
    extract = pv.ExtractBlock(Input=source)
    if hasattr(extract, "Selectors"):  # ParaView 5.10+
        extract.Selectors = ["/Root/" + name]
    else:
        raise SystemExit("imrad_figures: needs ParaView 5.10 or newer (ExtractBlock Selectors)")
    return extract


def main(argv):
    o = parse_args(argv)
    os.makedirs(o["out"], exist_ok=True)
    result = pv.XMLMultiBlockDataReader(FileName=[result_file(o["folder"], o["step"])])
    result.UpdatePipeline()
    names = result.PointData.keys()
    totals = integrals(result)
    layers = [n[2:] for n in names if n.startswith("E_") and n != "E_total" and not n.endswith("nm")]
    if not layers:
        raise SystemExit("imrad_figures: result.vtm has no E_<layer> arrays")
    layer = o["layer"] or max(layers, key=lambda n: totals.get("E_" + n, 0.0))
    if layer not in layers:
        raise SystemExit(f"imrad_figures: --layer {layer}: the emitting layers are {layers}")

    # 1. The converged solution.
    view = new_view(o["size"])
    show_coloured(result, view, "E_total", "E_total", "lux")
    save(view, result, os.path.join(o["out"], "e_total.png"), o["size"])
    pv.Delete(view)

    # 2. One layer's interaction mesh: its leaves as dark lines over its illuminance.
    meshes = pv.XMLMultiBlockDataReader(FileName=[os.path.join(o["folder"], "interaction_meshes.vtm")])
    block = extract_block(meshes, layer)
    view = new_view(o["size"])
    display = show_coloured(block, view, "E_" + layer, "E_" + layer, "lux")
    display.SetRepresentationType("Surface With Edges")
    display.EdgeColor = [0.1, 0.1, 0.1]
    save(view, block, os.path.join(o["out"], f"mesh_{layer}.png"), o["size"])
    pv.Delete(view)

    # 3. The layer's share of the total, and every layer's flux.
    share = pv.Calculator(Input=result)
    share.AttributeType = "Point Data"
    share.ResultArrayName = f"share_{layer}_percent"
    share.Function = f"100 * E_{layer} / (E_total + 1e-30)"
    view = new_view(o["size"])
    show_coloured(share, view, f"share_{layer}_percent", f"E_{layer} / E_total", "%",
                  allow_log=False)
    save(view, share, os.path.join(o["out"], f"share_{layer}.png"), o["size"])
    pv.Delete(view)

    total_flux = totals.get("E_total", 0.0)
    csv = os.path.join(o["out"], "per_layer_contribution.csv")
    with open(csv, "w") as out:
        out.write("layer,flux_lm,share_percent\n")
        for n in layers:
            flux = totals.get("E_" + n, 0.0)
            out.write(f"{n},{flux:.6g},{100.0 * flux / total_flux if total_flux > 0 else 0.0:.4g}\n")
        out.write(f"total,{total_flux:.6g},100\n")
    print("imrad_figures: wrote " + csv)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
