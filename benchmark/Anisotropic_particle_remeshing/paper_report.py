#!/usr/bin/env python3
"""Writes OUT_DIR/report.md from the runs of reproduce_paper.sh (plain python3).

    paper_report.py OUT_DIR [--check] [--doxygen FILE]

Reads OUT_DIR/meta.json, runs.tsv (one line per run of the program: id, experiment,
label, exit code, wall seconds, command), the program's JSON reports ID.json,
paper_numbers.tsv (the paper's numbers, typed in reproduce_paper.sh), and when present
peers.tsv, measures.tsv, peers_found.tsv, acvd_probe.txt and fig8.txt, and for Fig. 8 the
outputs fig7.off and fig8_q.off with the metric at their vertices (ID_metric.tensor).  Every
figure of the report but the paper's comes from these files.
--doxygen FILE: also the report's tables, from "All runs" to "Fig. 8", and "Fig. 16", as a Doxygen fragment
(\\subsection headers; the manual's page Reproducing_the_paper.txt is made with it).
--check (the reduced run): exit 1 unless every experiment ran (exit 0, a valid mesh, all
the Sec. 4.5 measures in its report; Fig. 8's two runs, Q' and Q = S R, among them), the
report has its sections (Fig. 8's measures by part of the plate too) and the Fig. 4
ordering holds (Eq. 21 gives the lowest G_area standard deviation of the three forces).
"""
import json
import math
import os
import sys

OUT = sys.argv[1]
CHECK = "--check" in sys.argv[2:]

EXPERIMENTS = [   # experiment key, title, run ids, what the paper asks (settings)
    ("fig4", "Fig. 4: the three forces (Eq. 21, 24, 25)", ["fig4_eq21", "fig4_eq24", "fig4_eq25"],
     "unit square (60 x 60 grid), M = diag(Stretch(x)^2, 1), Stretch(x) = 0.577 (9/0.577)^x in [0.577, 9], "
     "340 particles, seed 1, 100 iterations"),
    ("fig5", "Fig. 5: uniform diag(1000^2, 1)", ["fig5"], "unit square, M = diag(1000^2, 1), 2,000 particles"),
    ("fig6", "Fig. 6: Stretch(x) in [1, 100]", ["fig6"],
     "unit square, M = diag(Stretch(x)^2, 1), Stretch(x) = 1 + 99 x, 3,000 particles"),
    ("fig7", "Fig. 7 / 8: planar domain with holes, combined field", ["fig7", "fig8_q"],
     "a plate [0, 2] x [0, 1] with five square holes (the paper's \"Mesh Font\" outline is not available): "
     "isotropic density rho I, rho in [1, 100], on the left, the circular field (Stretch 1 to 10) on the right, "
     "20,000 particles; Q' = sqrt(M) (`fig7`, `--metric file:` with the tensors M) and the designed root "
     "Q = S R (`fig8_q`, `--metric root:` with the roots, Q^T Q = M)"),
    ("fig2", "Fig. 2: ellipsoid (10, 1, 1), stretch [1, 10]", ["fig2_aniso", "fig2_iso"],
     "ellipsoid (10, 1, 1) as a level-5 icosphere (10,242 vertices, Table 3), exact Eq. 30 metric, "
     "1,000 vertices; and the isotropic metric"),
    ("fig10", "Fig. 10: ellipsoid (100, 1, 1), stretch [1, 100]", ["fig10"],
     "ellipsoid (100, 1, 1) as a level-6 icosphere (40,962 vertices, Table 1), exact Eq. 30 metric "
     "(stretch sqrt(k_max / k_min) up to 100), 6,000 vertices, 100 iterations"),
    ("table2", "Fig. 1 / Table 2: Dupin cyclide", ["cyclide"],
     "Dupin cyclide 360 x 360 (129,600 vertices), exact Eq. 30 metric (stretch [1, 18]), 8,000 vertices, "
     "50 iterations"),
    ("fig9", "Fig. 9: isotropic density on a head", ["fig9"],
     "CGAL's head.off (2,918 triangles; the paper's Human Head has 53,696), M = rho I with "
     "rho = (abs(K_min) + abs(K_max)) / 2 from estimated curvatures (`--metric density`), 10,000 particles, 100 iterations"),
    ("fig15", "Fig. 15: circular field on a unit square of 50,920 triangles", ["fig15", "fig15_300"],
     "unit square as a 190 x 134 grid (50,920 triangles), circular field Eq. 31 (Stretch 1 to 10), "
     "20,000 particles, 100 iterations (the program's default) and 300"),
    ("table1", "Table 1 on one thread", ["cyclide_1t", "fig10_1t", "fig9_1t"],
     "the runs of Table 1 again with `--threads 1` (the paper's surface times are single-core)"),
    ("sec53", "Sec. 5.3: 6D mode on a subdivided CAD mesh", ["sec53"],
     "CGAL's fandisk.off after 3 midpoint subdivisions (828,544 triangles; the paper's Mechanism has 714,508), "
     "6D embedding [x, S n] with S = 3 % of the bounding-box diagonal, 50,000 particles, 100 iterations"),
]
QUALITY = [("G_min", "G_min"), ("G_avg", "G_avg"), ("theta_min_deg", "theta_min"), ("theta_avg_deg", "theta_avg"),
           ("percent_min_angle_below_30", "% < 30"), ("G_area_min", "G_area min"), ("G_area_avg", "G_area avg"),
           ("G_area_max", "G_area max"), ("G_area_std", "G_area std")]
HIGHER_IS_BETTER = {"G_min": True, "G_avg": True, "theta_min": True, "theta_avg": True, "pct_below_30": False,
                    "time_s": False, "hausdorff_pct": False}


def read_tsv(name):
    path = os.path.join(OUT, name)
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [line.rstrip("\n").split("\t") for line in f if line.strip()]


meta = json.load(open(os.path.join(OUT, "meta.json")))
runs = {}
order = []
for r in read_tsv("runs.tsv"):
    rid, exp, label, rc, wall, cmd = r[:6]
    rep = None
    jp = os.path.join(OUT, rid + ".json")
    if rc == "0" and os.path.exists(jp):
        rep = json.load(open(jp))
    runs[rid] = {"id": rid, "exp": exp, "label": label, "rc": int(rc), "wall": float(wall), "cmd": cmd, "json": rep}
    order.append(rid)
paper = {}
paper_source = {}
for key, qty, value, source in read_tsv("paper_numbers.tsv"):
    paper[(key, qty)] = float(value)
    paper_source[(key, qty)] = source
peers = read_tsv("peers.tsv")
measures = {r[0]: r[1] for r in read_tsv("measures.tsv") if len(r) > 1}
found = {r[0]: (r[1] == "1", r[2]) for r in read_tsv("peers_found.tsv")}


def fmt(x, digits=4):
    if x is None:
        return "-"
    if isinstance(x, str):
        return x
    if x != 0 and (abs(x) < 1e-3 or abs(x) >= 1e5):
        return "%.3e" % x
    return ("%%.%df" % digits) % x


def ours(rid, qty):
    """One of our figures by the paper's names, from the run's JSON report."""
    j = runs.get(rid, {}).get("json")
    if not j:
        return None
    q = j["quality"]
    return {"G_min": q["G_min"], "G_avg": q["G_avg"], "theta_min": q["theta_min_deg"], "theta_avg": q["theta_avg_deg"],
            "pct_below_30": q["percent_min_angle_below_30"], "time_s": j["timing"]["remeshing"],
            "hausdorff_pct": j.get("hausdorff_percent_bbox_diagonal")}[qty]


def verdict(qty, o, p):
    if o is None or p is None:
        return "-"
    better = o >= p if HIGHER_IS_BETTER[qty] else o <= p
    if qty == "time_s":
        return "faster" if better else "**slower**"
    return "at least as good" if better else "**worse**"


def speedup(p, o):
    if not p or not o:
        return "-"
    return "%.0f" % (p / o) if p / o >= 10 else "%.1f" % (p / o)


def chord_bound(rid):
    """A / ((3 sqrt(3) / 2) n_t) in % of the input's bounding-box diagonal (see the text of Table 3)."""
    j = runs.get(rid, {}).get("json")
    if not j:
        return None
    with open(j["input"]["path"]) as f:
        tokens = f.read().split()
    nv = int(tokens[1])
    xyz = [float(t) for t in tokens[4:4 + 3 * nv]]
    diag = sum((max(xyz[k::3]) - min(xyz[k::3])) ** 2 for k in range(3)) ** 0.5
    return 100.0 * j["parameters"]["embedded_area"] / (1.5 * 3 ** 0.5 * j["output"]["faces"]) / diag


def ellipsoid_distances(rid, a):
    """Distances of the output of run rid (the ellipsoid (a, 1, 1)) to the analytic ellipsoid at
    the centroids and edge midpoints of its triangles, first order |F| / |grad F|, in % of the
    diagonal: the largest of all, of those with |x| < 0.9 a and of those with |x| < 0.999 a."""
    j = runs.get(rid, {}).get("json")
    path = os.path.join(OUT, rid + ".off")
    if not j or not os.path.exists(path):
        return None
    tokens = open(path).read().split()
    nv, nf = int(tokens[1]), int(tokens[2])
    xyz = [float(t) for t in tokens[4:4 + 3 * nv]]
    k = 4 + 3 * nv
    inv = (1.0 / (a * a), 1.0, 1.0)
    diag = (4.0 * a * a + 8.0) ** 0.5
    best = [0.0, 0.0, 0.0]
    for _ in range(nf):
        m = int(tokens[k])
        v = [int(t) for t in tokens[k + 1:k + 1 + m]]
        k += 1 + m
        for wts in ((1 / 3.0, 1 / 3.0, 1 / 3.0), (0.5, 0.5, 0.0), (0.0, 0.5, 0.5), (0.5, 0.0, 0.5)):
            c = [sum(wts[t] * xyz[3 * v[t] + d] for t in range(3)) for d in range(3)]
            F = sum(c[d] * c[d] * inv[d] for d in range(3)) - 1.0
            g = sum((2.0 * c[d] * inv[d]) ** 2 for d in range(3)) ** 0.5
            dist = 100.0 * abs(F) / g / diag
            best[0] = max(best[0], dist)
            if abs(c[0]) < 0.9 * a:
                best[1] = max(best[1], dist)
            if abs(c[0]) < 0.999 * a:
                best[2] = max(best[2], dist)
    return best


def region_quality(rid, regions):
    """Sec. 4.5 measures of the faces of run rid's planar output (ID.off) in each region, a
    predicate of the face's centroid (x, y), in the metric at the output vertices
    (ID_metric.tensor, written by --output-metric; M_T the mean of the three, as the program
    measures).  G_area is the face's mapped area over the mean of the region's faces."""
    off, tens = os.path.join(OUT, rid + ".off"), os.path.join(OUT, rid + "_metric.tensor")
    if not (runs.get(rid, {}).get("json") and os.path.exists(off) and os.path.exists(tens)):
        return None
    tokens = open(off).read().split()
    nv, nf = int(tokens[1]), int(tokens[2])
    xy = [(float(tokens[4 + 3 * i]), float(tokens[5 + 3 * i])) for i in range(nv)]
    metric = [tuple(float(t) for t in line.split()) for line in open(tens)
              if line.strip() and not line.lstrip().startswith("#")]
    if len(metric) != nv or any(len(m) != 3 for m in metric):
        return None
    faces = {name: [] for name, _ in regions}   # (G, mapped area, min angle in degrees)
    k = 4 + 3 * nv
    for _ in range(nf):
        v = [int(t) for t in tokens[k + 1:k + 4]]
        k += 1 + int(tokens[k])
        a, b, c = (sum(metric[i][d] for i in v) / 3.0 for d in range(3))
        la = math.sqrt(a)   # the Cholesky factor of [a b; b c]: |L x| the length in M_T
        lb, lc = b / la, math.sqrt(max(c - b * b / a, 0.0))
        p = [(la * xy[i][0] + lb * xy[i][1], lc * xy[i][1]) for i in v]
        e = [math.hypot(p[(t + 1) % 3][0] - p[t][0], p[(t + 1) % 3][1] - p[t][1]) for t in range(3)]
        area = 0.5 * abs((p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[2][0] - p[0][0]) * (p[1][1] - p[0][1]))
        g = 2.0 * math.sqrt(3.0) * area / (0.5 * sum(e) * max(e)) if max(e) > 0 else 0.0
        angles = []
        for t in range(3):   # the angle opposite edge t
            x, y, z = e[t], e[(t + 1) % 3], e[(t + 2) % 3]
            angles.append(math.degrees(math.acos(max(-1.0, min(1.0, (y * y + z * z - x * x) / (2 * y * z))))))
        cx, cy = sum(xy[i][0] for i in v) / 3.0, sum(xy[i][1] for i in v) / 3.0
        for name, inside in regions:
            if inside(cx, cy):
                faces[name].append((g, area, min(angles)))
    out = {}
    for name, f in faces.items():
        if not f:
            continue
        n = float(len(f))
        mean_area = sum(t[1] for t in f) / n
        ga = [t[1] / mean_area for t in f]
        out[name] = {"faces": len(f), "G_min": min(t[0] for t in f), "G_avg": sum(t[0] for t in f) / n,
                     "theta_min": min(t[2] for t in f), "theta_avg": sum(t[2] for t in f) / n,
                     "pct_below_30": 100.0 * sum(1 for t in f if t[2] < 30.0) / n,
                     "G_area_std": math.sqrt(sum((g - 1.0) ** 2 for g in ga) / n)}
    return out


def parse_measure(line):
    t = line.split()
    return {t[i]: float(t[i + 1]) for i in range(0, len(t) - 1, 2)} if line else {}


lines = []
w = lines.append
w("# Reproducing Zhong et al. 2013: report")
w("")
w("Written by `benchmark/Anisotropic_particle_remeshing/reproduce_paper.sh` (%s run). Every figure below "
  "comes from the program's JSON reports of this run, but the paper's, which are typed in one table of the "
  "script (`paper_numbers.tsv` here, with their sources)." % meta["mode"])
w("")
w("| | |")
w("|---|---|")
w("| command | `%s` |" % meta["command"])
w("| source tree commit | %s |" % meta["commit"])
w("| binaries | `%s` (HEAD of its source tree: %s; the build may be older) |" % (meta["binaries"], meta["binaries_tree_commit"]))
w("| date | %s |" % meta["date"])
w("| machine | %s cores (`nproc`), %s; load average at the start %s |" % (meta["nproc"], meta["cpu"], meta["load"]))
w("| threads | %s |" % ("all cores" if int(meta.get("threads", 0)) == 0 else meta["threads"]))
w("| total wall time | %.1f s (inputs, all runs, peers, this report) |" % meta.get("total_wall_s", float("nan")))
w("")
w("Times: `remeshing` is the program's `timing.remeshing` (initialization, optimization and extraction, "
  "as the paper's times count; not reading the input or the measures), `wall` the whole process. The "
  "paper's times are one core of a Xeon X5160 at 3.0 GHz, but Sec. 5.3 (8 threads of an i7-3720QM).")
w("")

# ---- every run
w("## All runs (Sec. 4.5 measures, in the metric)")
w("")
w("| run | experiment | case | vertices | " + " | ".join(n for _, n in QUALITY) +
  " | Hausdorff % diag | remeshing s | wall s | valid |")
w("|" + "---|" * (len(QUALITY) + 8))
for rid in order:
    r = runs[rid]
    j = r["json"]
    if rid.endswith("_end"):
        continue   # the same run again for a second picture
    if not j:
        w("| %s | %s | %s | failed (exit %d) |" % (rid, r["exp"], r["label"], r["rc"]) + " |" * (len(QUALITY) + 4))
        continue
    q = j["quality"]
    w("| %s | %s | %s | %d | " % (rid, r["exp"], r["label"], j["output"]["vertices"]) +
      " | ".join(fmt(q[k], 2 if k.startswith("theta") or k.startswith("percent") else 3) for k, _ in QUALITY) +
      " | %s | %.2f | %.2f | %s |" % (fmt(j.get("hausdorff_percent_bbox_diagonal"), 4), j["timing"]["remeshing"],
                                      r["wall"], "yes" if j["extraction"]["valid"] else "no"))
w("")

# ---- ours beside the paper
w("## Ours beside the paper's numbers")
w("")
w("Ratio = ours / paper (for times: speed-up = paper / ours). The paper's 2D figures (4 to 8, 15) give their "
  "measures only inside the pictures, which the text we have does not carry: those experiments are reported "
  "above without a paper column.")
w("")
w("| experiment | quantity | paper | source | ours | ratio | verdict |")
w("|---|---|---|---|---|---|---|")
comparisons = [("cyclide", "table2", ["G_min", "G_avg", "theta_min", "theta_avg", "pct_below_30", "time_s"]),
               ("cyclide", "zhong2014", ["G_min", "G_avg", "theta_min", "theta_avg", "pct_below_30", "time_s"]),
               ("fig10", "table1_ellipsoid", ["time_s"]), ("cyclide", "table1_cyclide", ["time_s"]),
               ("fig9", "fig9", ["time_s"]), ("sec53", "sec53", ["time_s"]),
               ("cyclide", "table3_cyclide", ["hausdorff_pct"]), ("fig2_aniso", "table3_fig2", ["hausdorff_pct"]),
               ("fig10", "table3_fig10", ["hausdorff_pct"]), ("sec53", "table3_mechanism", ["hausdorff_pct"])]
worse = []
for rid, key, qtys in comparisons:
    for qty in qtys:
        p = paper.get((key, qty))
        o = ours(rid, qty)
        if p is None:
            continue
        if qty == "time_s":
            ratio = "speed-up " + speedup(p, o)
        else:
            ratio = "%.3g" % (o / p) if (o is not None and p) else "-"
        v = verdict(qty, o, p)
        if v.startswith("**") and qty != "time_s":
            worse.append((rid, key, qty, o, p))
        w("| %s | %s | %s | %s | %s | %s | %s |" % (rid, qty, fmt(p), paper_source[(key, qty)], fmt(o), ratio, v))
w("")
if worse:
    w("Where ours is worse than the paper's figure (Table 3 below says what is known of why):")
    w("")
    for rid, key, qty, o, p in worse:
        w("- %s, %s against %s: ours %s, paper %s." % (rid, qty, key, fmt(o), fmt(p)))
    w("")

# ---- Table 1
w("## Table 1: times of the surface experiments")
w("")
w("| model | paper | input vertices (ours) | output vertices | iterations | paper time s | ours remeshing s (all cores) | of which optimization s | speed-up | ours on one thread s | speed-up on one thread |")
w("|---|---|---|---|---|---|---|---|---|---|---|")
for rid, key, model in [("cyclide", "table1_cyclide", "Cyclide (Fig. 1)"), ("fig10", "table1_ellipsoid", "Ellipsoid (Fig. 10)"),
                        ("fig9", "fig9", "Head (Fig. 9)"), ("sec53", "sec53", "Mechanism / fandisk (Sec. 5.3, 8 threads in the paper)"),
                        ("fig2_aniso", None, "Ellipsoid (Fig. 2)")]:
    j = runs.get(rid, {}).get("json")
    if not j:
        w("| %s | %s | not run | | | | | | | | |" % (model, paper_source.get((key, "time_s"), "-")))
        continue
    p = paper.get((key, "time_s")) if key else None
    o = j["timing"]["remeshing"]
    j1 = runs.get(rid + "_1t", {}).get("json")
    o1 = j1["timing"]["remeshing"] if j1 else None
    w("| %s | %s | %d | %d | %d | %s | %.2f | %.2f | %s | %s | %s |" % (
        model, paper_source.get((key, "time_s"), "no time in the paper"), j["input"]["vertices"],
        j["output"]["vertices"], j["parameters"]["max_iterations"], fmt(p, 2), o, j["timing"]["optimization"],
        speedup(p, o),
        fmt(o1, 2), speedup(p, o1)))
w("")

# ---- Table 3
w("## Table 3: Hausdorff distances (% of the bounding-box diagonal)")
w("")
w("| model | input vertices | output vertices | paper | ours | ratio | ideal-mesh bound |")
w("|---|---|---|---|---|---|---|")
for rid, key, model in [("cyclide", "table3_cyclide", "Cyclide"), ("fig2_aniso", "table3_fig2", "Ellipsoid (Fig. 2)"),
                        ("fig2_iso", None, "Ellipsoid (Fig. 2), isotropic"),
                        ("fig10", "table3_fig10", "Ellipsoid (Fig. 10)"), ("sec53", "table3_mechanism", "Mechanism / fandisk 6D"),
                        ("fig9", None, "Head (Fig. 9)")]:
    j = runs.get(rid, {}).get("json")
    if not j:
        continue
    p = paper.get((key, "hausdorff_pct")) if key else None
    o = j.get("hausdorff_percent_bbox_diagonal")
    bound = chord_bound(rid) if rid in ("fig2_aniso", "fig10") else None
    w("| %s | %d | %d | %s | %s | %s | %s |" % (model, j["input"]["vertices"], j["output"]["vertices"], fmt(p, 6),
                                              fmt(o, 6), "%.3g" % (o / p) if (p and o is not None) else "-",
                                              fmt(bound, 6)))
w("")
for rid, a, model in (("fig2_aniso", 10.0, "Fig. 2, (10, 1, 1)"), ("fig10", 100.0, "Fig. 10, (100, 1, 1)")):
    e = ellipsoid_distances(rid, a)
    if e:
        w("- %s: distance of the output to the analytic ellipsoid (at its triangles' centroids and edge midpoints) "
          "at most %s %% of the diagonal; %s %% where |x| < 0.9 a, %s %% where |x| < 0.999 a." %
          (model, fmt(e[0], 6), fmt(e[1], 6), fmt(e[2], 6)))
w("")
w("The program's Hausdorff distance is two-sided, the largest distance over points sampling both meshes (the "
  "finer at the coarser one's density); the paper does not say how it measured its own. Ideal-mesh bound (the "
  "ellipsoids only, where the metric of Eq. 30 is the second fundamental form II and the surface is convex): a "
  "triangle with its vertices on the surface and a gap of at most e to it covers at most (3 sqrt(3) / 2) e of "
  "metric area (the equilateral triangle of II inscribed in the circle II(r, r) = 2 e of the osculating "
  "paraboloid), so n_t triangles covering the embedded area A have a gap of at least A / ((3 sqrt(3) / 2) n_t) "
  "somewhere, to second order; here in % of the diagonal, with A (`parameters.embedded_area`) and n_t of the run. "
  "A maximum distance below it is not reachable by a mesh with vertices on the surface.")
w("")

# ---- Fig. 4
w("## Fig. 4: the ordering of the forces")
w("")
w("| force | G_min | G_avg | theta_min | % < 30 | G_area min | G_area max | G_area std |")
w("|---|---|---|---|---|---|---|---|")
stds = {}
for f in ("eq21", "eq24", "eq25"):
    j = runs.get("fig4_" + f, {}).get("json")
    if not j:
        w("| %s | failed | | | | | | |" % f)
        continue
    q = j["quality"]
    stds[f] = q["G_area_std"]
    w("| %s | %.3f | %.3f | %.2f | %.2f | %.3f | %.3f | %.3f |" % (f, q["G_min"], q["G_avg"], q["theta_min_deg"],
                                                               q["percent_min_angle_below_30"], q["G_area_min"],
                                                               q["G_area_max"], q["G_area_std"]))
fig4_ok = len(stds) == 3 and stds["eq21"] < stds["eq24"] and stds["eq21"] < stds["eq25"]
w("")
w("Ordering (the paper: Eq. 21 gives the most uniform G_area, i.e. the lowest G_area std): **%s**." %
  ("holds" if fig4_ok else "does not hold"))
w("")

# ---- Fig. 8
w("## Fig. 8: Q = S R against Q' = sqrt(M)")
w("")
w("The paper (Sec. 5.1 on Figs. 7 and 8; Sec. 2.1): with the designed root Q = S R or with Q' = sqrt(M) in the "
  "force of Eq. 21, \"their mesh qualities are very close to each other\" in the two zoomed parts (the isotropic "
  "one and the circular one); and where M is isotropic, Q computed from M is neither unique nor smooth, so there "
  "Q' should be used. The paper gives no figure for either. Ours: Fig. 7's plate and field, the same M in both "
  "runs (`fig7`: the tensors, `--metric file:`; `fig8_q`: the roots Q = S R, R the polar frame around the "
  "circular field's centre everywhere, `--metric root:`, whose metric is Q^T Q = M), measured in that M.")
w("")
f8_rows = [("fig7", "Q' = sqrt(M)"), ("fig8_q", "Q = S R")]
f8_regions = [("whole plate", lambda x, y: True), ("isotropic part, x < 0.9", lambda x, y: x < 0.9),
              ("circular part, x > 1.1", lambda x, y: x > 1.1)]
f8_ran = all(runs.get(rid, {}).get("json") for rid, _ in f8_rows)
if f8_ran:
    w("| root | vertices | iterations | G_min | G_avg | theta_min | theta_min away from acute corners | theta_avg | % < 30 | G_area std | remeshing s |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    for rid, name in f8_rows:
        j = runs[rid]["json"]
        q = j["quality"]
        w("| %s (`%s`) | %d | %d | %.3f | %.3f | %.2f | %s | %.2f | %.3f | %.3f | %.2f |" % (
            name, rid, j["output"]["vertices"], j["optimization"]["iterations"], q["G_min"], q["G_avg"],
            q["theta_min_deg"], fmt(q.get("theta_min_away_from_acute_corners_deg"), 2), q["theta_avg_deg"],
            q["percent_min_angle_below_30"], q["G_area_std"], j["timing"]["remeshing"]))
    w("")
    ac = runs["fig7"]["json"].get("features", {}).get("acute_corners", {})
    forced = all(runs[rid]["json"]["quality"]["theta_min_deg"]
                 < runs[rid]["json"]["quality"].get("theta_min_away_from_acute_corners_deg", -1.0) for rid, _ in f8_rows)
    if ac.get("sectors_below_40_deg") and forced:
        w("In both runs theta_min is in the triangles of the %d corner sectors of the holes that are narrower "
          "than 40 degrees in the metric (the narrowest %.2f degrees); the next column leaves those triangles out." %
          (ac["sectors_below_40_deg"], ac["min_sector_angle_deg"]))
        w("")
    reg = {rid: region_quality(rid, f8_regions) for rid, _ in f8_rows}
    if all(reg.values()):
        w("By part of the plate (the faces whose centroid is in it; G_area over the part's mean area; computed by "
          "this script from `ID.off` and the metric at the output vertices `ID_metric.tensor`, the program's "
          "measure, as the whole-plate line checks):")
        w("")
        w("| part | root | faces | G_min | G_avg | theta_min | theta_avg | % < 30 | G_area std |")
        w("|---|---|---|---|---|---|---|---|---|")
        for name, _ in f8_regions:
            for rid, root in f8_rows:
                d = reg[rid].get(name)
                if d:
                    w("| %s | %s | %d | %.3f | %.3f | %.2f | %.2f | %.3f | %.3f |" % (
                        name, root, d["faces"], d["G_min"], d["G_avg"], d["theta_min"], d["theta_avg"],
                        d["pct_below_30"], d["G_area_std"]))
        w("")
    qa, qb = runs["fig8_q"]["json"]["quality"], runs["fig7"]["json"]["quality"]
    w("Q = S R minus Q': G_avg %+.4f, theta_min %+.2f, theta_avg %+.2f degrees, %% < 30 %+.3f, G_area std %+.4f." % (
        qa["G_avg"] - qb["G_avg"], qa["theta_min_deg"] - qb["theta_min_deg"], qa["theta_avg_deg"] - qb["theta_avg_deg"],
        qa["percent_min_angle_below_30"] - qb["percent_min_angle_below_30"], qa["G_area_std"] - qb["G_area_std"]))
    w("")
else:
    w("Not measured in this run: `fig7` or `fig8_q` failed (see All runs).")
    w("")
f8 = os.path.join(OUT, "fig8.txt")
if os.path.exists(f8) and open(f8).read().strip():
    w("The unit test `Optimizer.DesignedRootAndSquareRootGiveCloseQuality` (test_apr_core of the build) compares "
      "both through the API on an annulus 0.3 <= r <= 1 with a circular field (S = diag(4, 12), 1,500 "
      "particles, 80 iterations); its printout in this run:")
    w("")
    w("    " + open(f8).read().strip())
    w("")

# ---- peers
w("## Peers on the same inputs")
w("")
if peers:
    w("Peers are measured by `benchmark_tools measure` in the metric named in the last column (our own output "
      "too, on the same line, where the program's measure is not the same one).")
    w("")
    w("| run | experiment | program | exit | wall s | vertices | G_min | G_avg | theta_min | theta_avg | % < 30 | G_area std | measured in |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for p in peers:
        pid, exp, name, rc, wall, m = p[:6]
        d = parse_measure(m)
        metric = "Euclidean (identity tensors)" if exp == "sec53" else "the input's metric"
        w("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            pid, exp, name, rc, wall, fmt(d.get("vertices"), 0), fmt(d.get("G_min"), 3), fmt(d.get("G_avg"), 3),
            fmt(d.get("theta_min"), 2), fmt(d.get("theta_avg"), 2), fmt(d.get("pct_below_30"), 3),
            fmt(d.get("G_area_std"), 3), metric))
        if exp == "sec53" and "sec53" in measures:
            d = parse_measure(measures["sec53"])
            w("| sec53 | sec53 | ours | 0 | %.2f | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                runs["sec53"]["wall"], fmt(d.get("vertices"), 0), fmt(d.get("G_min"), 3), fmt(d.get("G_avg"), 3),
                fmt(d.get("theta_min"), 2), fmt(d.get("theta_avg"), 2), fmt(d.get("pct_below_30"), 3),
                fmt(d.get("G_area_std"), 3), metric))
    w("")
for name, (ok, path) in sorted(found.items()):
    if not ok:
        why = "not found or does not start"
        if name == "acvd" and os.path.exists(os.path.join(OUT, "acvd_probe.txt")):
            probe = open(os.path.join(OUT, "acvd_probe.txt")).read().strip()
            if probe:
                why = probe
        if meta["mode"] == "quick":
            why = "the reduced run runs no peer"
        w("- %s (`%s`): skipped, %s." % (name, path, why))
w("")
w("vorpalite has no user metric: its 6D mode lifts the normals by one global factor (`remesh:anisotropy=1.5`, "
  "assumed to be S = 0.02 x 1.5 = 3 % of the diagonal as ours), so its output and ours are both measured "
  "in the Euclidean metric there. ACVD (`AnisotropicRemeshingQ`) takes no metric either (its anisotropy comes "
  "from the surface's curvature, none on a plane); beside Fig. 15 it shows what it makes of the same input, "
  "measured in the circular field.")
w("")

# ---- pictures and commands
w("## Experiments: settings, commands, pictures")
w("")
if meta["mode"] == "quick":
    w("Reduced run (`--quick`): the particle counts and input sizes of the settings below are replaced by the "
      "small ones of the commands; no peer runs.")
    w("")
for key, title, ids, settings in EXPERIMENTS:
    w("### " + title)
    w("")
    w("Settings: " + settings + ". Program defaults otherwise (c_sigma = 0.3, borders and creases above 60 "
      "degrees kept as features, post-pass on).")
    w("")
    for rid in ids:
        r = runs.get(rid)
        if not r:
            w("- %s: not run in this run." % rid)
            continue
        w("- `%s` (%s): exit %d, %.2f s." % (rid, r["label"], r["rc"], r["wall"]))
        w("")
        w("      " + r["cmd"])
        w("")
    pics = [rid for rid in ids + [i + "_end" for i in ids] if rid in runs and os.path.exists(os.path.join(OUT, rid + ".svg"))
            and not rid.endswith("_1t")]
    if pics:
        w(" ".join("![%s](%s.svg)" % (rid, rid) for rid in pics))
        w("")
w("`$OUT` is the output folder, `$BUILD` the build folder.")
w("")

# ---- Fig. 16
FIG16_METHODS = [("ours", "ours (L-BFGS, Eq. 21)", "#1f77b4"), ("bossen", "Bossen-Heckbert 1996", "#d62728"),
                 ("shimada", "Shimada et al. 1997", "#2ca02c")]


def fig16_rows(fid):
    """The summary lines key=value of particle_baselines in OUT/fid.txt: {method: {tau: line}}."""
    path = os.path.join(OUT, fid + ".txt")
    res = {}
    if os.path.exists(path):
        for line in open(path):
            if line.startswith("method="):
                d = dict(t.split("=", 1) for t in line.split())
                res.setdefault(d["method"], {})[float(d["tau"])] = d
    return res


def fig16_reach(fid, method, level):
    """The first sampled iteration (and its time) at which the curve's G_avg reached level."""
    for r in fig16_curve(fid, method):
        if r[4] is not None and r[4] >= level:
            return r[0], r[1]
    return None


def fig16_curve(fid, method):
    path = os.path.join(OUT, "%s_%s.tsv" % (fid, method))
    rows = []
    if os.path.exists(path):
        for r in read_tsv(os.path.basename(path))[1:]:
            rows.append((int(r[0]), float(r[1]), float(r[2]), int(r[3]), None if r[4] == "-" else float(r[4]),
                         None if r[5] == "-" else float(r[5])))
    return rows


def fig16_svg(fid, title, tau):
    """Two panels: the largest move per iteration (units of h, log-log) and G_avg at the
    sampled iterations (log x), one line per method."""
    import math
    curves = {m: fig16_curve(fid, m) for m, _, _ in FIG16_METHODS}
    if not any(curves.values()):
        return None
    W, H, L, R, T, B = 440, 300, 60, 15, 30, 45
    it_max = max(max((r[0] for r in c), default=1) for c in curves.values())
    lx = lambda it: L + (W - L - R) * math.log10(it) / max(1e-9, math.log10(max(10, it_max)))
    moves = [r[2] for c in curves.values() for r in c if r[2] > 0]
    ylo = math.floor(math.log10(max(1e-9, min(moves)))) if moves else -4
    yhi = math.ceil(math.log10(max(moves))) if moves else 1
    ly = lambda v: T + (H - T - B) * (yhi - math.log10(max(v, 10 ** ylo))) / max(1, yhi - ylo)
    gs = [r[4] for c in curves.values() for r in c if r[4] is not None]
    glo = math.floor(10 * min(gs)) / 10 if gs else 0.0
    gy = lambda g: T + (H - T - B) * (1.0 - (g - glo) / max(1e-9, 1.0 - glo))
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">' % (2 * W, H + 20)]
    out.append('<text x="%d" y="15" text-anchor="middle" font-size="13">%s</text>' % (W, title))
    for panel in (0, 1):
        ox = panel * W
        out.append('<g transform="translate(%d,0)">' % ox)
        out.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="black"/>' % (L, T, W - L - R, H - T - B))
        e = 0
        while 10 ** e <= max(10, it_max):
            x = lx(10 ** e)
            out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/><text x="%.1f" y="%d" text-anchor="middle">%d</text>'
                       % (x, T, x, H - B, x, H - B + 14, 10 ** e))
            e += 1
        out.append('<text x="%d" y="%d" text-anchor="middle">iteration</text>' % ((L + W - R) // 2, H - B + 30))
        if panel == 0:
            for k in range(ylo, yhi + 1):
                y = ly(10 ** k)
                out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/><text x="%d" y="%.1f" text-anchor="end">1e%d</text>'
                           % (L, y, W - R, y, L - 4, y + 4, k))
            y = ly(tau)
            out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="black" stroke-dasharray="4,3"/>'
                       '<text x="%d" y="%.1f" text-anchor="end">tau</text>' % (L, y, W - R, y, W - R - 2, y - 3))
            out.append('<text x="12" y="%d" transform="rotate(-90 12 %d)" text-anchor="middle">largest move / h</text>'
                       % ((T + H - B) // 2, (T + H - B) // 2))
        else:
            g = glo
            while g <= 1.0 + 1e-9:
                y = gy(g)
                out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/><text x="%d" y="%.1f" text-anchor="end">%.1f</text>'
                           % (L, y, W - R, y, L - 4, y + 4, g))
                g += 0.1
            out.append('<text x="12" y="%d" transform="rotate(-90 12 %d)" text-anchor="middle">G_avg (raw dual)</text>'
                       % ((T + H - B) // 2, (T + H - B) // 2))
        for k, (m, name, color) in enumerate(FIG16_METHODS):
            c = curves[m]
            pts = [(lx(r[0]), ly(r[2]) if panel == 0 else gy(r[4])) for r in c if (panel == 0 and r[2] > 0) or (panel == 1 and r[4] is not None)]
            if len(pts) > 1:
                step = max(1, len(pts) // 1500)
                out.append('<polyline fill="none" stroke="%s" stroke-width="1.3" points="%s"/>'
                           % (color, " ".join("%.1f,%.1f" % p for p in pts[::step] + [pts[-1]])))
            if panel == 1:
                out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="2"/><text x="%d" y="%d">%s</text>'
                           % (W - R - 150, H - B - 12 - 14 * k, W - R - 132, H - B - 12 - 14 * k, color, W - R - 128,
                              H - B - 8 - 14 * k, name))
        out.append('</g>')
    out.append('</svg>')
    name = fid + ".svg"
    with open(os.path.join(OUT, name), "w") as f:
        f.write("\n".join(out) + "\n")
    return name


def fig16_meshes_svg(fid, title, a, b):
    """The three measured meshes where the runs stopped (fid_METHOD.off), side by side in
    the unit square, each triangle filled by its smallest angle in the metric: the metric
    diag(Stretch(x)^2, 1) is flat, (x, y) -> (U(x), y) with U' = Stretch an isometry, and
    the angles are those of the mapped triangle (its vertices mapped)."""
    import colorsys
    import math
    a, b = float(a), float(b)
    lnq = math.log(b / a)
    U = (lambda x: a * (math.exp(lnq * x) - 1.0) / lnq) if lnq != 0 else (lambda x: a * x)
    size, pad = 260, 20
    panels = []
    for m, name, _ in FIG16_METHODS:
        path = os.path.join(OUT, "%s_%s.off" % (fid, m))
        if not os.path.exists(path):
            return None
        tok = open(path).read().split()
        nv, nf = int(tok[1]), int(tok[2])
        xy = [(float(tok[4 + 3 * i]), float(tok[5 + 3 * i])) for i in range(nv)]
        k = 4 + 3 * nv
        tris = []
        for _ in range(nf):
            c = int(tok[k])
            tris.append([int(t) for t in tok[k + 1:k + 1 + c]])
            k += 1 + c
        panels.append((name, xy, tris))
    W = len(panels) * (size + pad) + pad
    out = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="11">'
           % (W, size + 60)]
    out.append('<text x="%d" y="15" text-anchor="middle" font-size="13">%s</text>' % (W // 2, title))
    for p_, (name, xy, tris) in enumerate(panels):
        ox, oy = pad + p_ * (size + pad), 40
        out.append('<text x="%d" y="33" text-anchor="middle">%s: %d vertices</text>' % (ox + size // 2, name, len(xy)))
        for t in tris:
            q = [(U(xy[i][0]), xy[i][1]) for i in t]
            angles = []
            for j in range(3):
                u = (q[(j + 1) % 3][0] - q[j][0], q[(j + 1) % 3][1] - q[j][1])
                v = (q[(j + 2) % 3][0] - q[j][0], q[(j + 2) % 3][1] - q[j][1])
                nu, nv_ = math.hypot(*u), math.hypot(*v)
                angles.append(math.degrees(math.acos(max(-1.0, min(1.0, (u[0] * v[0] + u[1] * v[1]) / (nu * nv_))))) if nu * nv_ > 0 else 0.0)
            hue = max(0.0, min(1.0, (min(angles) - 20.0) / 40.0)) / 3.0   # red at 20 degrees or less, green at 60
            r, g, bl = colorsys.hls_to_rgb(hue, 0.6, 0.8)
            pts = " ".join("%.1f,%.1f" % (ox + size * xy[i][0], oy + size * (1.0 - xy[i][1])) for i in t)
            out.append('<polygon points="%s" fill="#%02x%02x%02x" stroke="black" stroke-width="0.3"/>'
                       % (pts, int(255 * r), int(255 * g), int(255 * bl)))
    out.append('<text x="%d" y="%d" text-anchor="middle">fill: the smallest angle of the triangle in the metric, '
               'red 20 degrees or less to green 60</text>' % (W // 2, size + 55))
    out.append('</svg>')
    name = fid + "_meshes.svg"
    with open(os.path.join(OUT, name), "w") as f:
        f.write("\n".join(out) + "\n")
    return name


fig16_ok = None        # the ordering, at every tolerance of both cases
fig16_ran = None       # the three methods ran and gave valid meshes (the reduced run's check)
fig16_cases = read_tsv("fig16.tsv")
w("## Fig. 16: ours against Bossen-Heckbert 1996 and Shimada et al. 1997")
w("")
if not fig16_cases:
    w("Not run (the build has no `particle_baselines`).")
    w("")
else:
    w("`particle_baselines` (benchmark/Anisotropic_particle_remeshing/particle_baselines.cpp; the two baselines "
      "are implemented there only, not in the package): the unit square, M = diag(Stretch(x)^2, 1) with "
      "Stretch(x) = A (B/A)^x (the paper gives only the ranges), the same random initialization of N particles "
      "for the three methods (our sampling, density sqrt(det M), seed 1). Ours is the library's L-BFGS "
      "optimization (Eq. 21, c_sigma = 0.3, no feature curves: the paper's method), stopped by a visitor. "
      "Bossen-Heckbert: f(r) = (1 - r^4) exp(-r^4) along the edges of the Delaunay triangulation in the metric, "
      "edge split above 1.5 h and collapse below 0.5 h. Shimada et al.: ellipsoidal bubbles of diameter h in "
      "the metric, the bounded cubic force 5/4 w^3 - 19/8 w^2 + 9/8, a damped second-order system, bubbles "
      "deleted above an overlapping ratio of 1 and added in gaps every 10 iterations. The constants the papers "
      "cited leave open are ours (the comments of the source say which). h is the edge of the hexagonal "
      "packing of N particles in the metric. Neither baseline samples the border first, as the originals do: "
      "like ours without feature curves, their particles are only kept in the square.")
    w("")
    w("Convergence, the same rule for the three: a method has converged at iteration K for a tolerance tau "
      "when in each of the W = 10 iterations ending at K no particle moved more than tau h (in the metric) "
      "and the population did not change; one run gives K for each tau (the methods do not depend on it) and "
      "stops at the tightest. Time: the method's own single-threaded time to K (the quality measures are not "
      "timed). Quality at K, the same for the three: the particles' restricted anisotropic Voronoi dual "
      "(our `extract_mesh()` without its post-pass) measured in the metric; 'vertices' counts the particles "
      "added by its topology control.")
    w("")
    w("| case | method | tau | converged | iterations | time s | particles at K (start N) | vertices | G_min | G_avg | theta_min | theta_avg | % < 30 | G_area std |")
    w("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    fig16_ok, fig16_ran = True, True
    orderings = []
    all_res = {}
    for c in fig16_cases:
        fid, a, b, n, rc = c[:5]
        res = fig16_rows(fid)
        all_res[fid] = res
        label = "[%s, %s], %s" % (a, b, n)
        if rc != "0" or any(m not in res for m, _, _ in FIG16_METHODS):
            w("| %s | failed (exit %s) | | | | | | | | | | | | |" % (label, rc))
            fig16_ok = fig16_ran = False
            continue
        taus = sorted(res["ours"], reverse=True)
        for m, name, _ in FIG16_METHODS:
            for tau in taus:
                d = res[m].get(tau)
                if d is None:
                    fig16_ran = False
                    continue
                if d["valid"] != "1":
                    fig16_ran = False
                w("| %s | %s | %g | %s | %s | %.3f | %s (%s) | %s | %.3f | %.3f | %.2f | %.2f | %.2f | %.3f |" % (
                    label, name, tau, "yes" if d["converged"] == "1" else "**no** (cap)", d["iterations"],
                    float(d["time_s"]), d["particles"], d["n_initial"], d["vertices"], float(d["G_min"]),
                    float(d["G_avg"]), float(d["theta_min"]), float(d["theta_avg"]), float(d["pct_below_30"]),
                    float(d["G_area_std"])))
        for tau in taus:
            its = {m: int(res[m][tau]["iterations"]) for m, _, _ in FIG16_METHODS if tau in res[m]}
            if len(its) < 3:
                continue
            ok = res["ours"][tau]["converged"] == "1" and its["ours"] < its["bossen"] and its["ours"] < its["shimada"]
            fig16_ok = fig16_ok and ok
            orderings.append("- %s, tau = %g: ours %d, Bossen-Heckbert %d, Shimada %d iterations: %s." % (
                label, tau, its["ours"], its["bossen"], its["shimada"], "holds" if ok else "**does not hold**"))
    w("")
    w("Ordering of Fig. 16 (ours converges in fewer iterations than both baselines), case by case:")
    w("")
    lines.extend(orderings)
    w("")
    # the iterations each method needs to reach the G_avg the weakest one ends with (from the curves)
    reach_rows = []
    for c in fig16_cases:
        fid, a, b, n = c[:4]
        res = all_res.get(fid, {})
        if len(res) < 3 or not fig16_curve(fid, "ours"):
            continue
        tmin = min(res["ours"])
        level = min(float(res[m][tmin]["G_avg"]) for m, _, _ in FIG16_METHODS if tmin in res[m])
        cells = []
        for m, name, _ in FIG16_METHODS:
            r = fig16_reach(fid, m, level)
            cells.append("%d (%.3f s)" % r if r else "never")
        reach_rows.append("| [%s, %s], %s | %.3f | %s |" % (a, b, n, level, " | ".join(cells)))
    if reach_rows:
        w("Iterations (and time) to the G_avg that the weakest of the three ends with (at the tightest tau), "
          "read from the curves, i.e. at iterations 1-5 and then every factor 1.2 (an upper bound within that "
          "sampling):")
        w("")
        w("| case | G_avg level | " + " | ".join(name for _, name, _ in FIG16_METHODS) + " |")
        w("|---|---|---|---|---|")
        lines.extend(reach_rows)
        w("")
    variants = read_tsv("fig16_variants.tsv")
    if variants:
        w("The same rule on variants (no curves): other seeds of the common initialization, and the baselines "
          "with other step constants (at most 10,000 iterations). Iterations to convergence at tau = "
          "0.01 / 0.003 / 0.001 (a cap marked *), the particles at the end and G_avg at the tightest tau:")
        w("")
        w("| case | variant | " + " | ".join(name for _, name, _ in FIG16_METHODS) + " |")
        w("|---|---|---|---|---|")
        for v in variants:
            vid, vlabel, a, b, n, rc = v[:6]
            res = fig16_rows(vid)
            cells = []
            for m, _, _ in FIG16_METHODS:
                d = res.get(m)
                if not d:
                    cells.append("-" if rc == "0" else "failed (exit %s)" % rc)
                    continue
                taus = sorted(d, reverse=True)
                last = d[taus[-1]]
                cells.append("%s; %s particles, G_avg %.3f" % (
                    " / ".join(d[t]["iterations"] + ("" if d[t]["converged"] == "1" else "*") for t in taus),
                    last["particles"], float(last["G_avg"])))
            w("| [%s, %s], %s | %s | %s |" % (a, b, n, vlabel, " | ".join(cells)))
        w("")
    w("The paper (Sec. 6.2), all three in Matlab, convergence criterion not stated; for [1, 3.95] with 340 "
      "particles it gives no number (\"both their methods show slower convergence rate than ours\"):")
    w("")
    w("| Stretch in [2.53, 10], 1,000 particles | paper: iterations | paper: time s | this run: iterations at tau = %s | this run: time s |" %
      " / ".join("%g" % t for t in sorted(all_res.get("fig16_high", {}).get("ours", {}), reverse=True)))
    w("|---|---|---|---|---|")
    for m, name, _ in FIG16_METHODS:
        d = all_res.get("fig16_high", {}).get(m, {})
        taus = sorted(d, reverse=True)
        w("| %s | %s | %s | %s | %s |" % (
            name, fmt(paper.get(("fig16_" + m, "iterations")), 0), fmt(paper.get(("fig16_" + m, "time_s")), 2),
            " / ".join(d[t]["iterations"] for t in taus) or "-",
            " / ".join("%.3f" % float(d[t]["time_s"]) for t in taus) or "-"))
    w("")
    pics = []
    for c in fig16_cases:
        fid, a, b, n = c[:4]
        res = all_res.get(fid, {})
        tau = min(res["ours"]) if "ours" in res else 0.001
        name = fig16_svg(fid, "Stretch in [%s, %s], %s particles" % (a, b, n), tau)
        if name:
            pics.append("![%s](%s)" % (fid, name))
    if pics:
        w("Convergence curves (left: the largest move of each iteration over h, the dashed line the tightest tau; "
          "right: G_avg of the raw dual at iterations 1-5 and then every factor 1.2):")
        w("")
        w(" ".join(pics))
        w("")
    meshes = []
    for c in fig16_cases:
        fid, a, b, n = c[:4]
        name = fig16_meshes_svg(fid, "Fig. 16, Stretch in [%s, %s], %s particles: the meshes where the runs stopped" % (a, b, n), a, b)
        if name:
            meshes.append("![%s meshes](%s)" % (fid, name))
    if meshes:
        w("The measured meshes where each run stopped (the raw dual at the tightest tau), as Fig. 16 shows them:")
        w("")
        w(" ".join(meshes))
        w("")
    w("Commands (`fig16.tsv`; each wrote `ID.txt`, `ID.log` and the curves `ID_METHOD.tsv`):")
    w("")
    for c in fig16_cases:
        w("- `%s`: exit %s, %s s" % (c[0], c[4], c[5]))
        w("")
        w("      " + c[6])
        w("")

w("## Not reproduced")
w("")
w("- Fig. 7's \"Mesh Font\" domain: a plate with five square holes instead (Fig. 8 on that plate).")
w("- Table 1's Hand, Club and Car, Sec. 5.3's F1 and Fig. 17's Fertility (Boissonnat et al.): their inputs "
  "and metrics are not available.")
w("- The paper's Human Head (53,696 triangles) and Mechanism (714,508): CGAL's head.off (2,918) and a "
  "subdivided fandisk stand in.")
w("")

report = "\n".join(lines) + "\n"
with open(os.path.join(OUT, "report.md"), "w") as f:
    f.write(report)
print("report: %s" % os.path.join(OUT, "report.md"))

if "--doxygen" in sys.argv[2:]:
    target = sys.argv[sys.argv.index("--doxygen") + 1]
    frag = []
    inside = False
    count = 0
    for line in lines:
        if line.startswith("## "):
            inside = (line.startswith("## All runs") or line.startswith("## Fig. 16")
                      or (inside and not line.startswith("## Peers") and not line.startswith("## Not reproduced")))
            if inside:
                count += 1
                frag.append("\\subsection aprPaperRun%d %s" % (count, line[3:]))
            continue
        if inside and not line.startswith("!["):   # the pictures stay in the report
            frag.append(line)
    with open(target, "w") as f:
        f.write("\n".join(frag).rstrip() + "\n")
    print("doxygen fragment: %s" % target)

if CHECK:
    problems = []
    for key, title, ids, _ in EXPERIMENTS:
        for rid in ids:
            r = runs.get(rid)
            if r is None:
                if key in ("fig9", "sec53") and not os.path.exists(os.path.join(OUT, "inputs", "head.off")):
                    continue   # no data set: skipped, said on stderr
                problems.append("%s: not run" % rid)
                continue
            j = r["json"]
            if r["rc"] != 0 or not j:
                problems.append("%s: exit %d" % (rid, r["rc"]))
                continue
            if not j["extraction"]["valid"]:
                problems.append("%s: no valid mesh" % rid)
            for k, _ in QUALITY:
                if not isinstance(j["quality"].get(k), (int, float)):
                    problems.append("%s: quality.%s missing" % (rid, k))
            if not isinstance(j["timing"].get("remeshing"), (int, float)):
                problems.append("%s: timing.remeshing missing" % rid)
    for section in ("## All runs", "## Ours beside the paper's numbers", "## Table 1", "## Table 3",
                    "## Fig. 4: the ordering", "## Fig. 8: Q = S R", "## Experiments"):
        if section not in report:
            problems.append("report: no section '%s'" % section)
    if "| table2" not in report and "| cyclide (" not in report:
        problems.append("report: no Table 2 comparison row")
    if f8_ran and "| isotropic part, x < 0.9 | Q = S R |" not in report:
        problems.append("Fig. 8: no measures by part of the plate (ID.off and ID_metric.tensor of fig7 and fig8_q)")
    if not fig4_ok:
        problems.append("Fig. 4: Eq. 21 does not give the lowest G_area std (%s)" % stds)
    if fig16_ran is False:
        problems.append("Fig. 16: particle_baselines failed or gave an invalid mesh (fig16.tsv)")
    if fig16_ran and "## Fig. 16" not in report:
        problems.append("report: no section '## Fig. 16'")
    if problems:
        print("reproduce_paper.sh --quick: FAILED")
        for p in problems:
            print("  " + p)
        sys.exit(1)
    print("reproduce_paper.sh --quick: every experiment ran, report complete, Fig. 4 ordering holds "
          "(G_area std eq21 %.4f < eq24 %.4f, eq25 %.4f)" % (stds["eq21"], stds["eq24"], stds["eq25"]))
    if fig16_ran is None:
        print("  Fig. 16 not run (no particle_baselines in the build)")
    else:
        print("  Fig. 16 ran; its ordering (ours in fewer iterations than both baselines, not asserted) %s" %
              ("holds" if fig16_ok else "does not hold at every tolerance: see the report"))
