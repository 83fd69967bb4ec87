#!/usr/bin/env python3
# SPDX-License-Identifier: BSD-3-Clause
"""Per-planner distributions of a `pliant bench` run, as a Markdown table.

Reads the SQLite database that OMPL's `ompl_benchmark_statistics LOG -d DB` writes and prints,
for each planner config: exact solutions / runs, time median and quartiles (unsolved runs count
at the time they used, i.e. the limit), and over exact solutions the median planner cost
(`best_cost`, the objective's), median swept-once deformation cost, median length and the
number of distinct paths (by length to 1e-6), so that equal costs are not one path found twice.

Usage: scripts/bench_summary.py DB [DB ...]
"""
import sqlite3
import statistics
import sys


def quartiles(values):
    """(q1, median, q3) by linear interpolation; (nan, nan, nan) for no values."""
    if not values:
        return (float("nan"),) * 3
    v = sorted(values)

    def at(q):
        x = q * (len(v) - 1)
        lo = int(x)
        hi = min(lo + 1, len(v) - 1)
        return v[lo] + (v[hi] - v[lo]) * (x - lo)

    return at(0.25), at(0.5), at(0.75)


def fmt(x, digits=3):
    if x != x:  # NaN
        return "–"
    if abs(x) >= 1000:
        return f"{x:,.0f}".replace(",", " ")
    return f"{x:.{digits}g}"


def summarize(db):
    con = sqlite3.connect(db)
    experiment = con.execute("SELECT name FROM experiments LIMIT 1").fetchone()[0]
    planners = con.execute("SELECT id, name FROM plannerConfigs ORDER BY id").fetchall()
    rows = []
    for pid, name in planners:
        runs = con.execute(
            "SELECT time, solved, approximate_solution, best_cost, deformation_cost, solution_length "
            "FROM runs WHERE plannerid = ?", (pid,)).fetchall()
        exact = [r for r in runs if r[1] and not r[2]]
        t1, tm, t3 = quartiles([r[0] for r in runs])
        cost = statistics.median([r[3] for r in exact]) if exact else float("nan")
        deform = statistics.median([r[4] for r in exact if r[4] is not None]) if exact else float("nan")
        length = statistics.median([r[5] for r in exact]) if exact else float("nan")
        distinct = len({round(r[5], 6) for r in exact})
        rows.append(f"| {experiment} | {name.replace('geometric_', '')} | {len(exact)}/{len(runs)} | "
                    f"{fmt(tm)} [{fmt(t1)}, {fmt(t3)}] | {fmt(cost)} | {fmt(deform)} | {fmt(length)} | "
                    f"{distinct} |")
    return rows


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 1
    print("| scene | planner | exact | time s, median [q1, q3] | median cost | median deformation "
          "| median length | distinct paths |")
    print("|---|---|---|---|---|---|---|---|")
    for db in argv[1:]:
        for row in summarize(db):
            print(row)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
