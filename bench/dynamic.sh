#!/usr/bin/env bash
# Dynamic changes against from-scratch solves on a data scene (issue 6): solves the scene with
# its changes list, then for each step k compares `imrad probe --after-changes` of the scene
# with the first k changes against `imrad probe` of the scene edited by hand to the same state
# (materials, lumens, photometry, sun, transform, geometry), at the grid points and at points
# on every surface. Prints per change: correction and propagation time, their ratio to a full
# solve, meshes scaled/recomputed, and the RMS / max difference from scratch.
# Usage: bench/dynamic.sh [build dir] [scene] (default build/release, daylit_office_changes).
# Environment: DYNAMIC_STEPS="1,7" compares only those steps; DYNAMIC_FLAGS="--full-propagation"
# is passed to the changed solve and its probes (the paper's propagation, for comparisons).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/release}
scene=${2:-$root/data/scenes/daylit_office_changes.json}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
imrad=$build/apps/imrad
"$imrad" solve "$scene" -o "$work/changed" --quiet ${DYNAMIC_FLAGS:-}
"$imrad" solve "$scene" -o "$work/full" --quiet --no-changes
/usr/bin/python3 - "$imrad" "$scene" "$work" <<'PY'
import copy, csv, json, math, os, subprocess, sys
imrad, scene_path, work = sys.argv[1:4]
base = json.load(open(scene_path))
scene_dir = os.path.dirname(os.path.abspath(scene_path))
full = json.load(open(f"{work}/full/stats.json"))
changed = json.load(open(f"{work}/changed/stats.json"))
full_s = full["wall_s"]["total"] - full["wall_s"].get("write", 0.0) - full["wall_s"].get("grids", 0.0)
fluxes = {name: v.get("source_flux_lm", 0.0) for name, v in full["per_layer"].items()}

# Probe points: the workplane grid and a lattice 1 mm in front of the room's faces.
g = base["grids"][0]
pts = []
for i in range(g["nu"]):
    for j in range(g["nv"]):
        s, t = (i + .5) / g["nu"], (j + .5) / g["nv"]
        pts.append([g["origin"][k] + s * g["u"][k] + t * g["v"][k] for k in range(3)] + g["normal"])
for x in [0.5 + 0.5 * i for i in range(11)]:
    for y in [0.5 + 0.5 * j for j in range(7)]:
        pts.append([x, y, 0.001, 0, 0, 1]); pts.append([x, y, 2.799, 0, 0, -1])
    for z in [0.3 + 0.4 * k for k in range(6)]:
        pts.append([x, 3.999, z, 0, -1, 0])
with open(f"{work}/points.csv", "w") as f:
    f.write("x,y,z,nx,ny,nz\n")
    for p in pts: f.write(",".join(f"{v:.6g}" for v in p) + "\n")

def edit(scene, change):
    op = change["op"]
    if op == "set_reflectance":
        name = f"changed_{change['layer']}"
        for gm in scene["geometry"]:
            if gm["layer"] == change["layer"]:
                m = copy.deepcopy(scene["materials"][gm["material"]]); m["reflectance"] = change["value"]
                scene["materials"][name] = m; gm["material"] = name
    elif op == "scale_flux":
        for l in scene["luminaires"]:
            if l["layer"] == change["layer"]:
                n = sum(1 for q in scene["luminaires"] if q["layer"] == change["layer"])
                l["lumens"] = l.get("lumens", fluxes[change["layer"]] / n) * change["factor"]
    elif op == "set_photometry":
        for l in scene["luminaires"]:
            if l["name"] == change["luminaire"]:
                if "lumens" not in l: l["lumens"] = None
                l["photometry"] = change["photometry"]
                if l["lumens"] is None: del l["lumens"]
    elif op == "set_sun":
        scene["sky"]["sun"]["altitude_deg"] = change["altitude_deg"]
    elif op == "move":
        for gm in scene["geometry"]:
            if gm["layer"] == change["layer"]:
                t = gm.setdefault("transform", {}); old = t.get("translate", [0, 0, 0])
                t["translate"] = [old[k] + change["translate"][k] for k in range(3)]
    elif op == "remove":
        scene["geometry"] = [gm for gm in scene["geometry"] if gm["layer"] != change["layer"]]
        scene["luminaires"] = [l for l in scene.get("luminaires", []) if l["layer"] != change["layer"]]
    elif op == "add":
        scene["geometry"].append(change["geometry"])
    else:
        raise SystemExit(f"bench/dynamic.sh: no scratch edit for op {op}")

def probe(scene, name, after):
    path = f"{scene_dir}/.bench_dynamic_{name}.json"  # beside the scene: relative paths resolve
    json.dump(scene, open(path, "w"))
    try:
        out = f"{work}/{name}.csv"
        subprocess.run([imrad, "probe", path, "--points", f"{work}/points.csv", "-o", out, "--quiet"]
                       + (["--after-changes"] + os.environ.get("DYNAMIC_FLAGS", "").split() if after else []),
                       check=True)
        return [float(r["E_total"]) for r in csv.DictReader(open(out))]
    finally:
        os.remove(path)

print(f"full solve {full_s:.2f} s ({full['iterations']} iterations); {len(pts)} probe points")
print(f"{'k':>2} {'op':<16} {'corr_s':>8} {'prop_s':>8} {'ratio':>8} {'scaled':>6} {'recomp':>6} {'delta':>5} {'rms%':>7} {'max%':>7} {'bias%':>7}")
steps = [int(k) for k in os.environ.get("DYNAMIC_STEPS", "").split(",") if k]
scratch = copy.deepcopy(base); scratch["changes"] = []
for k, change in enumerate(base["changes"], 1):
    edit(scratch, change)
    if steps and k not in steps: continue
    staged = copy.deepcopy(base); staged["changes"] = base["changes"][:k]
    a, b = probe(staged, f"after{k}", True), probe(scratch, f"scratch{k}", False)
    mean = sum(b) / len(b)
    rel = [(x - y) / y for x, y in zip(a, b) if y > 0.01 * mean]
    rms = 100 * math.sqrt(sum(r * r for r in rel) / len(rel)); mx = 100 * max(abs(r) for r in rel)
    bias = 100 * sum(rel) / len(rel)
    cs = changed["changes"][k - 1]
    print(f"{k:>2} {cs['op']:<16} {cs['correction_s']:>8.3f} {cs['propagation_s']:>8.3f} "
          f"{(cs['correction_s'] + cs['propagation_s']) / full_s:>8.4f} {cs['meshes_scaled']:>6} "
          f"{cs['meshes_recomputed']:>6} {cs.get('delta_shots', 0):>5} {rms:>7.3f} {mx:>7.3f} {bias:>7.3f}")
PY
