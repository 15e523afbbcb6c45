#!/usr/bin/env python3
"""Compare Strata's interpolators with gdal_grid on the same points and grid.

Reads what `bench_interpolation --export DIR` wrote (see bench/InterpolationExport.cpp), runs
gdal_grid (nearest, invdist, invdistnn with 12 neighbours, linear) on the same points and grid,
and prints run times and errors side by side:
  synthetic/  grid error against the known truth, value differences to ours, LOOCV per fold;
  site/ real/ per-horizon LOOCV of gdal_grid against ours (ours stacks thicknesses, gdal grids
              each horizon's elevation on its own), and cells where gdal's horizons cross.
"auto" is ours choosing per variable the interpolator, and per unit thickness, depth or
elevation, with the lowest LOOCV (like picking gdal's best method per horizon, slightly
optimistic); the method it starts from only breaks ties. gdal_grid's LOOCV
runs one process per fold: the held-out point is removed with -where and the value is gridded
on a 1 x 1 cell centred on it. Standard library only.
"""
import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import time

METHODS = [
    ("nearest", "nearest"),
    ("invdist", "invdist:power=2"),                           # gdal default: every point
    ("invdistnn12", "invdistnn:power=2:max_points=12:radius=1e12"),  # like our idw
    ("linear", "linear"),                                     # Delaunay, nearest outside hull
]


def read_grid(d):
    x0, y0, dx, dy, nx, ny = open(os.path.join(d, "grid.txt")).read().split()
    return float(x0), float(y0), float(dx), float(dy), int(nx), int(ny)


def read_points(path):
    rows = []
    with open(path) as f:
        next(f)
        for line in f:
            i, x, y, z = line.strip().split(",")
            rows.append((int(i), float(x), float(y), float(z)))
    return rows


def read_cells(path):
    out = {}
    with open(path) as f:
        for line in f:
            i, j, z = line.split()
            out[(int(i), int(j))] = float(z)
    return out


def gdal_grid(vrt, layer, alg, x0, x1, y0, y1, nx, ny, dst, where=None):
    """Run gdal_grid to a Float64 ENVI raster; return (seconds, values keyed by (i, j))."""
    cmd = ["gdal_grid", "-q", "-l", layer, "-zfield", "z", "-a", alg,
           "-txe", repr(x0), repr(x1), "-tye", repr(y0), repr(y1),
           "-outsize", str(nx), str(ny), "-ot", "Float64", "-of", "ENVI", vrt, dst]
    if where:
        cmd[1:1] = ["-where", where]
    t0 = time.perf_counter()
    subprocess.run(cmd, check=True, capture_output=True)
    seconds = time.perf_counter() - t0
    raw = open(dst, "rb").read()
    vals = struct.unpack("<%dd" % (nx * ny), raw)
    # North-up: the first row written is the northernmost (j = ny - 1).
    cells = {(c, ny - 1 - r): vals[r * nx + c] for r in range(ny) for c in range(nx)}
    return seconds, cells


def stats(errors):
    if not errors:
        return float("nan"), float("nan")
    return math.sqrt(sum(e * e for e in errors) / len(errors)), max(abs(e) for e in errors)


def loocv(vrt, layer, alg, points, tmp):
    """One gdal_grid process per fold; returns (rmse, max, seconds per fold, folds)."""
    errors, total = [], 0.0
    for pid, x, y, z in points:
        s, cells = gdal_grid(vrt, layer, alg, x - 0.5, x + 0.5, y - 0.5, y + 0.5, 1, 1,
                             os.path.join(tmp, "fold.raw"), where="id <> %d" % pid)
        total += s
        errors.append(cells[(0, 0)] - z)
    rmse, mx = stats(errors)
    return rmse, mx, total / max(len(points), 1), len(points)


def write_local_copy(d, name, x0, y0):
    """The same points shifted to the grid origin, to expose gdal's float32 arithmetic."""
    pts = read_points(os.path.join(d, name + ".csv"))
    local = name + "_local"
    with open(os.path.join(d, local + ".csv"), "w") as f:
        f.write("id,x,y,z\n")
        for i, x, y, z in pts:
            f.write("%d,%r,%r,%r\n" % (i, x - x0, y - y0, z))
    open(os.path.join(d, local + ".csvt"), "w").write("Integer,Real,Real,Real\n")
    vrt = open(os.path.join(d, name + ".vrt")).read()
    open(os.path.join(d, local + ".vrt"), "w").write(
        vrt.replace('"%s"' % name, '"%s"' % local).replace(name + ".csv", local + ".csv"))
    return os.path.join(d, local + ".vrt"), local


def synthetic(root, tmp):
    d = os.path.join(root, "synthetic")
    x0, y0, dx, dy, nx, ny = read_grid(d)
    x1, y1 = x0 + nx * dx, y0 + ny * dy
    truth = read_cells(os.path.join(d, "truth.txt"))
    points = read_points(os.path.join(d, "points.csv"))
    ours = json.load(open(os.path.join(d, "ours.json")))
    vrt = os.path.join(d, "points.vrt")
    print("== synthetic: %d points on a known smooth surface, %d x %d cells of %g m, "
          "origin (%g, %g)" % (len(points), nx, ny, dx, x0, y0))
    print("%-22s %10s %10s %9s %10s %10s %12s" % ("method", "grid_rmse", "grid_max", "grid_s",
                                                  "loocv_rmse", "loocv_max", "s_per_fold"))
    for name in ("nearest", "idw", "kriging", "linear", "universal-kriging", "auto"):
        o = ours[name]
        print("%-22s %10.4f %10.4f %9.4f %10.4f %10.4f %12.2e" % (
            "strata " + name, o["grid_rmse_m"], o["grid_max_m"], o["grid_seconds"],
            o["loocv_rmse_m"], o["loocv_max_m"], o["loocv_seconds"] / o["folds"]))
    ours_cells = {n: read_cells(os.path.join(d, "ours_%s.txt" % n))
                  for n in ("nearest", "idw", "kriging")}
    diffs = []
    for name, alg in METHODS:
        s, cells = gdal_grid(vrt, "points", alg, x0, x1, y0, y1, nx, ny,
                             os.path.join(tmp, "grid.raw"))
        g_rmse, g_max = stats([cells[k] - truth[k] for k in truth])
        l_rmse, l_max, per_fold, _ = loocv(vrt, "points", alg, points, tmp)
        print("%-22s %10.4f %10.4f %9.4f %10.4f %10.4f %12.2e" % (
            "gdal_grid " + name, g_rmse, g_max, s, l_rmse, l_max, per_fold))
        twin = {"nearest": "nearest", "invdistnn12": "idw"}.get(name)
        if twin:
            diffs.append((name, twin, stats([cells[k] - ours_cells[twin][k] for k in truth])))
        if name == "invdist":
            lvrt, llayer = write_local_copy(d, "points", x0, y0)
            _, lcells = gdal_grid(lvrt, llayer, alg, 0.0, nx * dx, 0.0, ny * dy, nx, ny,
                                  os.path.join(tmp, "local.raw"))
            diffs.append(("invdist at (%g, %g)" % (x0, y0), "invdist at (0, 0)",
                          stats([cells[k] - lcells[k] for k in truth])))
    print("value differences on the grid (rmse, max, metres):")
    for a, b, (r, m) in diffs:
        print("  %-28s vs %-20s %.3e  %.3e" % (a, b, r, m))


def records(path):
    return {(r["interpolator"], r["horizon"]): r for r in json.load(open(path))}


def layer_cake(root, label, tmp):
    d = os.path.join(root, label)
    if not os.path.isdir(d):
        return
    x0, y0, dx, dy, nx, ny = read_grid(d)
    x1, y1 = x0 + nx * dx, y0 + ny * dy
    horizons = [line.split() for line in open(os.path.join(d, "horizons.txt"))]
    methods = ("thickness", "depth", "elevation")
    ours = {m: records(os.path.join(d, "ours_%s.json" % m)) for m in methods}
    fixed = ("kriging", "universal-kriging")
    short = {"kriging": "krig", "universal-kriging": "ukrig"}
    print("\n== %s: %d horizons, %d x %d cells of %g m; LOOCV rmse of each horizon's "
          "elevation, metres" % (label, len(horizons), nx, ny, dx))
    head = "%-10s %4s |" % ("horizon", "n") + "".join(" %11s" % n for n, _ in METHODS)
    for m in methods:
        head += " | %s:" % m + "".join(" %6s" % short[n] for n in fixed)
    head += " | %8s %8s" % ("auto", "nested")
    print(head)
    best, grids = {}, {name: [] for name, _ in METHODS}
    gdal_seconds, gdal_folds = 0.0, 0
    for hname, horizon, count in horizons:
        vrt = os.path.join(d, hname + ".vrt")
        points = read_points(os.path.join(d, hname + ".csv"))
        row = "%-10s %4d |" % (horizon, len(points))
        for name, alg in METHODS:
            r, _, per_fold, n = loocv(vrt, hname, alg, points, tmp)
            gdal_seconds += per_fold * n
            gdal_folds += n
            _, cells = gdal_grid(vrt, hname, alg, x0, x1, y0, y1, nx, ny,
                                 os.path.join(tmp, "h.raw"))
            grids[name].append(cells)
            best.setdefault(horizon, []).append((r, name))
            row += " %11.3f" % r
        for m in methods:
            row += " | " + " " * len(m)
            for n in fixed:
                o = ours[m].get((n, horizon))
                row += " %6s" % ("%.3f" % o["rmse_m"] if o else "-")
        o = ours["thickness"].get(("auto", horizon))
        row += " | %8s" % ("%.3f" % o["rmse_m"] if o else "-")
        row += " %8s" % ("%.3f" % o["nested_rmse_m"] if o and "nested_rmse_m" in o else "-")
        print(row)
    fold_rows = [r for r in ours["thickness"].values() if r["interpolator"] == "kriging"]
    ours_seconds = sum(r["seconds"] for r in fold_rows)
    ours_folds = sum(r["count"] for r in fold_rows)
    print("seconds per fold: gdal_grid %.2e (one process per fold), strata kriging %.2e (all "
          "folds in one process)" % (gdal_seconds / max(gdal_folds, 1),
                                     ours_seconds / max(ours_folds, 1)))
    print("best gdal_grid method per horizon against strata's best fixed kind per method and "
          "auto (its choice for the horizon's own variable: kind/method; auto does not depend "
          "on the method it starts from):")
    ranked = [(k, m) for m in methods for k in fixed] + [("auto", "thickness")]
    wins = {km: 0 for km in ranked}
    nested_wins, nested_rows = 0, 0
    for hname, horizon, count in horizons:
        r, name = min(best[horizon])
        line = "  %-10s gdal %-12s %7.3f |" % (horizon, name, r)
        for kind, method in ranked:
            o = ours[method].get((kind, horizon))
            if o:
                wins[(kind, method)] += o["rmse_m"] < r - 5e-4
                if kind == "auto" and "nested_rmse_m" in o:
                    nested_rows += 1
                    nested_wins += o["nested_rmse_m"] < r - 5e-4
        for m in methods:
            o = min((ours[m][(k, horizon)] for k in fixed if (k, horizon) in ours[m]),
                    key=lambda o: o["rmse_m"], default=None)
            if o:
                line += " %s/%s %.3f" % (short[o["interpolator"]], m[:5], o["rmse_m"])
        o = ours["thickness"].get(("auto", horizon))
        if o:
            chosen = "/".join(filter(None, (o.get("chosen", "auto"), o.get("method"))))
            line += " | auto %.3f (%s)" % (o["rmse_m"], chosen)
            if "nested_rmse_m" in o:
                line += " nested %.3f" % o["nested_rmse_m"]
        print(line)
    for kind, method in ranked:
        print("strata %s (%s) below gdal's best (by > 0.5 mm) on %d of %d horizons" % (
            kind if kind != "auto" else "auto", method if kind != "auto" else "any method",
            wins[(kind, method)], len(horizons)))
    if nested_rows:
        print("strata auto, nested LOOCV (the choice made again without each hole), below gdal's "
              "best (itself chosen on the folds) on %d of %d horizons" % (nested_wins, nested_rows))
    for name, _ in METHODS:
        g = grids[name]
        crossing = sum(1 for key in g[0] if any(g[k + 1][key] > g[k][key] + 1e-3
                                                for k in range(len(g) - 1)))
        print("cells where gdal_grid %-12s horizons cross: %d of %d (%.1f %%)" % (
            name, crossing, nx * ny, 100.0 * crossing / (nx * ny)))
    print("cells where strata horizons cross: " +
          open(os.path.join(d, "ours_crossing.txt")).read().strip())


def main():
    root = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        synthetic(root, tmp)
        layer_cake(root, "site", tmp)
        layer_cake(root, "real", tmp)


if __name__ == "__main__":
    main()
