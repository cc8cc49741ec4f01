#!/usr/bin/env python3
"""The table of bench/eval_grasps.sh, from its folder of plans and checks."""
import json
import os
import statistics
import sys


def spearman(xs, ys):
    def ranks(v):
        order = sorted(range(len(v)), key=lambda i: v[i])
        r = [0.0] * len(v)
        i = 0
        while i < len(v):
            j = i
            while j + 1 < len(v) and v[order[j + 1]] == v[order[i]]:
                j += 1
            for k in range(i, j + 1):
                r[order[k]] = (i + j) / 2
            i = j + 1
        return r
    if len(xs) < 3:
        return None
    rx, ry = ranks(xs), ranks(ys)
    mx, my = statistics.mean(rx), statistics.mean(ry)
    sxy = sum((a - mx) * (b - my) for a, b in zip(rx, ry))
    sx = sum((a - mx) ** 2 for a in rx) ** 0.5
    sy = sum((b - my) ** 2 for b in ry) ** 0.5
    return None if sx == 0 or sy == 0 else sxy / (sx * sy)


def main(folder):
    rows = {}
    for line in open(os.path.join(folder, "runs")):
        name, fingers, rc = line.split()
        plan_path = os.path.join(folder, f"{name}.{fingers}.json")
        checks = []
        seconds = None
        if os.path.exists(plan_path + ".check"):
            checks = [json.loads(l) for l in open(plan_path + ".check")]
            seconds = json.load(open(plan_path))["stats"]["seconds"]["total"]
        rows.setdefault(int(fingers), []).append((name, int(rc), checks, seconds))
    print("| fingers | runs | exit 1 | top-1 holds with its forces (where any returned can) "
          "| top-1 force closure (where any returned is) | top-1 slip-free at mu (where any is feasible) "
          "| reported / optimum at mu/safety, median (max) "
          "| Spearman(score, epsilon), median | Spearman(score, capacity), median "
          "| top-1 epsilon / best returned, median | plan s, median |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for fingers in sorted(rows):
        runs = rows[fingers]
        h_ok = h_n = fc_ok = fc_n = sf_ok = sf_n = 0
        ratios, rho_e, rho_c, eps_rel, secs = [], [], [], [], []
        for name, rc, checks, seconds in runs:
            if seconds is not None:
                secs.append(seconds)
            if not checks:
                continue
            top = checks[0]
            if any(c.get("can_hold") for c in checks):
                h_n += 1
                h_ok += bool(top.get("reported_within_margin")) and bool(top["planner_holds"])
            if any(c["force_closure"] for c in checks):
                fc_n += 1
                fc_ok += top["force_closure"]
                eps_rel.append(top["epsilon"] / max(c["epsilon"] for c in checks))
            if any(c["load_feasible"] for c in checks):
                sf_n += 1
                sf_ok += top["reported_slip_free"]
            if top["reported_slip_free"] and top["optimum_at_margin"]:
                ratios.append(top["reported_max_normal_force"] / top["optimum_at_margin"])
            scores = [c["score"] for c in checks]
            # Capacity ranks as 1 / optimum at mu/safety (the limit is one number per
            # hand), so plans without a finger-force limit rank the same way.
            inv_opt = [1 / c["optimum_at_margin"] if c["optimum_at_margin"] else 0.0 for c in checks]
            for rhos, values in ((rho_e, [c["epsilon"] for c in checks]), (rho_c, inv_opt)):
                rho = spearman(scores, values)
                if rho is not None:
                    rhos.append(rho)
        exit1 = sum(1 for r in runs if r[1] == 1)
        med = lambda v, f="{:.2f}": f.format(statistics.median(v)) if v else "-"
        ratio = f"{statistics.median(ratios):.2f} ({max(ratios):.2f})" if ratios else "-"
        print(f"| {fingers} | {len(runs)} | {exit1} | {h_ok}/{h_n} | {fc_ok}/{fc_n} | {sf_ok}/{sf_n} "
              f"| {ratio} | {med(rho_e)} | {med(rho_c)} | {med(eps_rel)} | {med(secs, '{:.3f}')} |")


if __name__ == "__main__":
    main(sys.argv[1])
