#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""The cube-wall study of issue 10 (docs/benchmarks.md, "Cube-wall study").

  cube_wall_study.py run OUT [--pliant BIN] [--jobs N] [--only NAME ...]
      For every placement of data/benchmarks/cube_wall_study/placements.txt, runs
      `pliant bench study.cfg` with that start and goal (-D overrides) in N shards at once,
      into OUT/NAME/ (logs and every solved path), then `ompl_benchmark_statistics` into
      OUT/NAME.db. A placement whose database exists is skipped, so an interrupted study resumes.

  cube_wall_study.py report OUT [--svg FILE]
      Per placement and planner config: solved runs, time median [q1, q3] (unsolved runs count
      at the time they used), integral cost median [q1, q3] over exact solutions, the hole every
      solved path goes through and the number of distinct paths; then the thesis' comparisons
      as two-sided Mann-Whitney U tests, and an SVG of the time and cost distributions.

Python 3 standard library only (the U test uses the normal approximation with the tie
correction, adequate for 30 + 30 samples).
"""
import argparse
import math
import os
import sqlite3
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from bench_summary import fmt, quartiles  # noqa: E402  (the same distributions as the stock tables)
STUDY = os.path.join(HERE, "..", "data", "benchmarks", "cube_wall_study")
CONFIG = os.path.join(STUDY, "study.cfg")
PLACEMENTS = os.path.join(STUDY, "placements.txt")

# The scene's holes (data/scenarios/cube_wall_thesis.cfg): centre x, y and the wall's mid-plane z.
HOLES = {"A": (0.165, 0.245), "B": (0.325, 0.245)}
WALL_Z = 0.24


def read_placements():
    rows = []
    with open(PLACEMENTS) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            fields = line.split()
            if len(fields) < 9:
                sys.exit(f"{PLACEMENTS}: a placement needs 9 numbers after its name: {line!r}")
            name = fields[0]
            try:
                sx, sy, sz, st, gx, gy, gz, gt = (float(v) for v in fields[1:9])
            except ValueError:
                sys.exit(f"{PLACEMENTS}: not a number in {line!r}")
            rows.append({"name": name, "start": (sx, sy, sz, st), "goal": (gx, gy, gz, gt),
                         "meets": " ".join(fields[9:])})
    return rows


def overrides(p):
    d = []
    for key, (x, y, z, theta) in (("start", p["start"]), ("goal", p["goal"])):
        d += [f"problem:{key}.x={x}", f"problem:{key}.y={y}", f"problem:{key}.z={z}",
              f"problem:{key}.theta={theta}"]
    return d


def run(args):
    os.makedirs(args.out, exist_ok=True)
    for p in read_placements():
        if args.only and p["name"] not in args.only:
            continue
        db = os.path.join(args.out, p["name"] + ".db")
        if os.path.exists(db):
            print(f"{p['name']}: {db} exists, skipped", flush=True)
            continue
        folder = os.path.join(args.out, p["name"])
        os.makedirs(folder, exist_ok=True)
        defines = [a for d in overrides(p) for a in ("-D", d)]

        def shard(i):
            log = os.path.join(folder, f"{p['name']}.{i}.log")
            cmd = [args.pliant, "bench", CONFIG, "--shard", f"{i}/{args.jobs}", "--out", log] + defines
            if args.runs:
                cmd += ["--runs", str(args.runs)]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            return log

        print(f"{p['name']}: running {args.jobs} shards", flush=True)
        with ThreadPoolExecutor(args.jobs) as pool:
            logs = list(pool.map(shard, range(1, args.jobs + 1)))
        subprocess.run(["ompl_benchmark_statistics"] + logs + ["-d", db + ".tmp"], check=True,
                       stdout=subprocess.DEVNULL)
        os.replace(db + ".tmp", db)
        print(f"{p['name']}: {db}", flush=True)


# ---- report --------------------------------------------------------------------------------

def mann_whitney(x, y):
    """Two-sided Mann-Whitney U test: (U of x, p). Normal approximation with the tie and
    continuity corrections; p = nan if either sample is empty or every value is tied."""
    n1, n2 = len(x), len(y)
    if n1 == 0 or n2 == 0:
        return float("nan"), float("nan")
    pooled = sorted([(v, 0) for v in x] + [(v, 1) for v in y])
    ranks = [0.0] * len(pooled)
    ties = 0.0
    i = 0
    while i < len(pooled):
        j = i
        while j + 1 < len(pooled) and pooled[j + 1][0] == pooled[i][0]:
            j += 1
        for k in range(i, j + 1):
            ranks[k] = (i + j) / 2.0 + 1.0
        t = j - i + 1
        ties += t ** 3 - t
        i = j + 1
    r1 = sum(r for r, (_, g) in zip(ranks, pooled) if g == 0)
    u1 = r1 - n1 * (n1 + 1) / 2.0
    n = n1 + n2
    var = n1 * n2 / 12.0 * ((n + 1) - ties / (n * (n - 1)))
    if var <= 0:
        return u1, float("nan")
    z = (abs(u1 - n1 * n2 / 2.0) - 0.5) / math.sqrt(var)
    return u1, math.erfc(max(z, 0.0) / math.sqrt(2.0))


def fisher_exact(a_solved, a_runs, b_solved, b_runs):
    """Two-sided Fisher exact test of solved counts (2 x 2 table): p of tables as or less likely."""
    n, row, col = a_runs + b_runs, a_runs, a_solved + b_solved

    def prob(k):
        return math.comb(col, k) * math.comb(n - col, row - k) / math.comb(n, row)

    observed = prob(a_solved)
    lo, hi = max(0, row + col - n), min(row, col)
    return min(1.0, sum(prob(k) for k in range(lo, hi + 1) if prob(k) <= observed * (1 + 1e-9)))


def read_path(file):
    states = []
    with open(file) as f:
        for line in f:
            fields = line.split()
            if fields:
                states.append(tuple(float(v) for v in fields))
    return states


def holes_used(states):
    """The holes a path goes through: where it crosses the wall's mid-plane (the rigid centre
    point is the body origin, so a feasible crossing lies in a hole)."""
    used = []
    for a, b in zip(states, states[1:]):
        if (a[2] - WALL_Z) * (b[2] - WALL_Z) < 0 or (b[2] == WALL_Z and a[2] != WALL_Z):
            t = (WALL_Z - a[2]) / (b[2] - a[2])
            x, y = a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])
            used.append(min(HOLES, key=lambda h: math.hypot(x - HOLES[h][0], y - HOLES[h][1])))
    return used


def fmt_p(p):
    if p != p:
        return "–"
    return "< 1e-4" if p < 1e-4 else f"{p:.2g}"


def load(out, name):
    con = sqlite3.connect(os.path.join(out, name + ".db"))
    configs = {}
    for pid, pname in con.execute("SELECT id, name FROM plannerConfigs ORDER BY id"):
        short = pname.replace("geometric_", "")
        runs = con.execute("SELECT time, solved, approximate_solution, integral_cost, solution_length, run_index "
                           "FROM runs WHERE plannerid = ?", (pid,)).fetchall()
        times = [r[0] for r in runs]
        exact = [r for r in runs if r[1] and not r[2]]
        holes = {"A": 0, "B": 0, "both": 0}
        for r in exact:
            file = os.path.join(out, name, f"study_{short}_{r[5]}.path")
            used = set(holes_used(read_path(file))) if os.path.exists(file) else set()
            if used:
                holes["both" if len(used) > 1 else used.pop()] += 1
        configs[short] = {"runs": len(runs), "times": times, "solved": len(exact),
                          "costs": [r[3] for r in exact if r[3] is not None],
                          "distinct": len({round(r[4], 6) for r in exact}), "holes": holes}
    return configs


# The thesis' comparisons: (claim, planner config, baseline config, measure).
PAIRS = [("GradienT-RRT faster than T-RRT at the same nFailMax", "rejected_nf10", "core_nf10", "times"),
         ("GradienT-RRT faster than T-RRT at the same nFailMax", "rejected_nf20", "core_nf20", "times"),
         ("GradienT-RRT faster than T-RRT at the same nFailMax", "every_nf10", "core_nf10", "times"),
         ("GradienT-RRT faster than T-RRT at the same nFailMax", "every_nf20", "core_nf20", "times"),
         ("T-RRT lower cost than GradienT-RRT", "core_nf10", "rejected_nf10", "costs"),
         ("T-RRT lower cost than GradienT-RRT", "core_nf20", "rejected_nf20", "costs"),
         ("T-RRT lower cost than GradienT-RRT", "core_nf10", "every_nf10", "costs"),
         ("T-RRT lower cost than GradienT-RRT", "core_nf20", "every_nf20", "costs"),
         ("nFailMax changes our T-RRT core (10 vs OMPL's stock rule)", "core_nf10", "TRRT", "times"),
         ("nFailMax changes our T-RRT core (20 vs OMPL's stock rule)", "core_nf20", "TRRT", "times")]


def svg(results, file):
    """Box plots (q1-q3, median, whiskers to min/max) of time (log scale) and integral cost per
    placement (columns) and planner config (boxes)."""
    names = list(results)
    configs = list(next(iter(results.values())))
    pw, ph, top, left, gap = 230, 200, 40, 60, 30
    width = left + len(names) * (pw + gap)
    height = top + 2 * (ph + 90)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
           'font-family="sans-serif" font-size="11">',
           f'<rect width="{width}" height="{height}" fill="white"/>']
    colours = ["#444444", "#1f77b4", "#aec7e8", "#d62728", "#ff9896", "#2ca02c", "#98df8a"]
    for row, (measure, label, log) in enumerate((("times", "time, s (log)", True), ("costs", "integral cost", False))):
        y0 = top + row * (ph + 90)
        values = [v for n in names for c in configs for v in results[n][c][measure] if v == v]
        if not values:
            continue
        lo, hi = min(values), max(values)
        if log:
            lo = max(lo, 1e-3)
            f = lambda v: math.log10(max(v, lo))
            lo_t, hi_t = f(lo), f(hi)
        else:
            f = lambda v: v
            lo_t, hi_t = 0.0, hi
        span = (hi_t - lo_t) or 1.0
        yv = lambda v: y0 + ph - (f(v) - lo_t) / span * ph
        out.append(f'<text x="10" y="{y0 + ph / 2}" transform="rotate(-90 10 {y0 + ph / 2})">{label}</text>')
        for tick in ([10 ** k for k in range(math.floor(lo_t), math.ceil(hi_t) + 1)] if log
                     else [hi_t * k / 4 for k in range(5)]):
            if lo_t - 1e-9 <= f(tick) <= hi_t + 1e-9:
                out.append(f'<text x="{left - 4}" y="{yv(tick) + 4}" text-anchor="end">{fmt(tick, 2)}</text>')
                out.append(f'<line x1="{left}" x2="{width - gap}" y1="{yv(tick)}" y2="{yv(tick)}" stroke="#eeeeee"/>')
        for col, n in enumerate(names):
            x0 = left + col * (pw + gap)
            out.append(f'<rect x="{x0}" y="{y0}" width="{pw}" height="{ph}" fill="none" stroke="#999999"/>')
            if row == 0:
                out.append(f'<text x="{x0 + pw / 2}" y="{top - 10}" text-anchor="middle">{n}</text>')
            bw = pw / len(configs)
            for k, c in enumerate(configs):
                v = [x for x in results[n][c][measure] if x == x]
                cx = x0 + (k + 0.5) * bw
                if row == 1:
                    out.append(f'<text x="{cx}" y="{y0 + ph + 12}" text-anchor="end" '
                               f'transform="rotate(-60 {cx} {y0 + ph + 12})">{c}</text>')
                if not v:
                    continue
                q1, m, q3 = quartiles(v)
                col_ = colours[k % len(colours)]
                out.append(f'<line x1="{cx}" x2="{cx}" y1="{yv(min(v))}" y2="{yv(max(v))}" stroke="{col_}"/>')
                out.append(f'<rect x="{cx - bw * 0.3}" y="{yv(q3)}" width="{bw * 0.6}" '
                           f'height="{max(yv(q1) - yv(q3), 1)}" fill="{col_}" fill-opacity="0.5" stroke="{col_}"/>')
                out.append(f'<line x1="{cx - bw * 0.3}" x2="{cx + bw * 0.3}" y1="{yv(m)}" y2="{yv(m)}" '
                           'stroke="black" stroke-width="2"/>')
    out.append("</svg>")
    with open(file + ".tmp", "w") as f:
        f.write("\n".join(out) + "\n")
    os.replace(file + ".tmp", file)


def report(args):
    placements = [p for p in read_placements() if os.path.exists(os.path.join(args.out, p["name"] + ".db"))]
    if not placements:
        sys.exit(f"{args.out}: no placement databases (run first)")
    results = {p["name"]: load(args.out, p["name"]) for p in placements}
    print("| placement | planner | solved | time s, median [q1, q3] | integral cost, median [q1, q3] "
          "| hole A / B / both | distinct paths |")
    print("|---|---|---|---|---|---|---|")
    for p in placements:
        for c, r in results[p["name"]].items():
            t1, tm, t3 = quartiles(r["times"])
            c1, cm, c3 = quartiles(r["costs"])
            h = r["holes"]
            print(f"| {p['name']} | {c} | {r['solved']}/{r['runs']} | {fmt(tm)} [{fmt(t1)}, {fmt(t3)}] | "
                  f"{fmt(cm)} [{fmt(c1)}, {fmt(c3)}] | {h['A']} / {h['B']} / {h['both']} | {r['distinct']} |")
    print()
    print("| claim | placement | config vs baseline | medians | U | p | direction |")
    print("|---|---|---|---|---|---|---|")
    verdicts = {}
    for claim, a, b, measure in PAIRS:
        for p in placements:
            r = results[p["name"]]
            if a not in r or b not in r:
                continue
            x, y = r[a][measure], r[b][measure]
            u, pv = mann_whitney(x, y)
            mx, my = statistics.median(x) if x else float("nan"), statistics.median(y) if y else float("nan")
            # The claim's direction: config below baseline (faster, or cheaper).
            if len(x) < 3 or len(y) < 3:
                d = "not testable (fewer than 3 solved)"
            elif pv != pv or pv >= 0.05:
                d = "no difference (p >= 0.05)"
            else:
                d = "as claimed" if u < len(x) * len(y) / 2.0 else "reversed"
            verdicts.setdefault((claim, a, b), []).append(d)
            print(f"| {claim} | {p['name']} | {a} vs {b} | {fmt(mx)} vs {fmt(my)} | {fmt(u)} | {fmt_p(pv)} | {d} |")
    print()
    print("| placement | config vs baseline | solved | Fisher exact p |")
    print("|---|---|---|---|")
    for _, a, b, measure in PAIRS:
        if measure != "times":
            continue
        for p in placements:
            r = results[p["name"]]
            if a in r and b in r:
                pv = fisher_exact(r[a]["solved"], r[a]["runs"], r[b]["solved"], r[b]["runs"])
                print(f"| {p['name']} | {a} vs {b} | {r[a]['solved']}/{r[a]['runs']} vs {r[b]['solved']}/{r[b]['runs']} "
                      f"| {fmt_p(pv)} |")
    print()
    print("| claim | config vs baseline | as claimed / no difference / reversed / not testable (placements) |")
    print("|---|---|---|")
    for (claim, a, b), ds in verdicts.items():
        print(f"| {claim} | {a} vs {b} | {ds.count('as claimed')} / {ds.count('no difference (p >= 0.05)')} / "
              f"{ds.count('reversed')} / {ds.count('not testable (fewer than 3 solved)')} |")
    if args.svg:
        svg(results, args.svg)
        print(f"\nwrote {args.svg}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run")
    r.add_argument("out")
    r.add_argument("--pliant", default=os.path.join(HERE, "..", "build", "pliant"))
    r.add_argument("--jobs", type=int, default=2)
    r.add_argument("--runs", type=int, default=0, help="runs per planner config (default: the config's)")
    r.add_argument("--only", nargs="*")
    rep = sub.add_parser("report")
    rep.add_argument("out")
    rep.add_argument("--svg")
    args = ap.parse_args()
    if args.command == "run":
        run(args)
    else:
        report(args)


if __name__ == "__main__":
    main()
