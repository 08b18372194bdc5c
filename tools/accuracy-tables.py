#!/usr/bin/env python3
"""Markdown tables of an accuracy run (accuracy.csv + accuracy.json in DIR), as pasted into
studies/accuracy/README.md "Last run": the worst max error in u per operation and scalar
(all regimes), the worst double regime, the correctly rounded floor, and the 4u goal; then the
peers_ operations (rot beside Eigen and glm, README "Peers") in a table of their own.

    tools/accuracy-tables.py build/studies
"""
import csv
import json
import sys
from collections import defaultdict


def fmt(x):
    return f"{x:.3g}"


def main(folder):
    side = json.load(open(f"{folder}/accuracy.json"))
    worst = defaultdict(float)      # (scalar, op, alg) -> max over regimes of max_u
    regime = {}                      # (scalar, op, alg) -> regime of that max
    nan = defaultdict(int)
    ops, algs = [], defaultdict(list)
    for r in csv.DictReader(open(f"{folder}/accuracy.csv")):
        key = (r["scalar"], r["operation"], r["algorithm"])
        if r["operation"] not in ops:
            ops.append(r["operation"])
        if r["algorithm"] not in algs[r["operation"]]:
            algs[r["operation"]].append(r["algorithm"])
        if r["regime"] == "all":
            continue
        v = float(r["value"])
        if r["metric"] == "max_u" and (key not in regime or v > worst[key]):
            worst[key], regime[key] = v, r["regime"]
        if r["metric"] == "nan_count":
            nan[key] += int(float(r["value"]))
    goal = {(g["operation"], g["algorithm"]): g for g in side["goal"]["per_operation"]}
    cfg = side["configuration"]
    print(f"{side['operations']} operations x {len(cfg.get('scalars', []))} scalars x "
          f"{side['inputs_per_operation_per_scalar']} inputs per operation and scalar, "
          f"{side['run_time_seconds']:.0f} s wall; git {side['build'].get('git_revision', '?')}; "
          f"4u goal (double) met by {side['goal']['met']} of {side['goal']['of']}.\n")
    print("| operation | algorithm | float max u | double max u (worst regime) | long double max u | double floor | 4u met |")
    print("|---|---|---|---|---|---|---|")
    euler = defaultdict(lambda: defaultdict(list))
    peers = [op for op in ops if op.startswith("peers_")]
    ops = [op for op in ops if not op.startswith("peers_")]
    for op in ops:
        family = next((f for f in ("quaternion_to_euler", "matrix_to_euler", "euler_to_quaternion",
                                   "euler_to_matrix") if op.startswith(f + "_")), None)
        for alg in algs[op]:
            if alg == "correctly-rounded":
                continue
            cells = []
            for s in ("float", "double", "long-double"):
                k = (s, op, alg)
                if k not in regime:
                    cells.append("–")
                    continue
                c = fmt(worst[k])
                if s == "double":
                    c += f" ({regime[k]})"
                if nan[k]:
                    c += f", NaN {nan[k]}"
                cells.append(c)
            g = goal.get((op, alg))
            if family and alg == "rot":
                for sc in ("float", "double", "long-double"):
                    if (sc, op, alg) in regime:
                        euler[family][sc].append(worst[(sc, op, alg)])
                euler[family]["floor"].append(g["correctly_rounded_max_u"] if g else 0)
                euler[family]["met"].append(op[len(family) + 1:] if g and g["met"] else None)
                continue
            if family:
                continue
            floor = fmt(g["correctly_rounded_max_u"]) if g else fmt(worst.get(("double", op, "correctly-rounded"), 0))
            met = ("yes" if g["met"] else "no") if g else ""
            print(f"| {op} | {alg} | {cells[0]} | {cells[1]} | {cells[2]} | {floor} | {met} |")
    print("\n| operation (intrinsic sequences) | float max u | double max u | long double max u | double floor | 4u met in double |")
    print("|---|---|---|---|---|---|")
    for fam, d in euler.items():
        met = [m for m in d["met"] if m]
        worst_of = lambda sc: fmt(max(d[sc])) if d[sc] else "–"
        print(f"| {fam} | {worst_of('float')} | {worst_of('double')} | {worst_of('long-double')} | "
              f"{fmt(max(d['floor']))} | {len(met)}/{len(d['met'])} ({', '.join(met) if met else 'none'}) |")
    if not peers:
        return
    # The floor of a peers_ op: its own correctly-rounded rows (normalize), else those of the
    # library op whose inputs it shares (ops_peers.cpp).
    shares = {"peers_quaternion_to_matrix": "quaternion_to_matrix", "peers_matrix_to_quaternion": "matrix_to_quaternion",
              "peers_slerp": "slerp", "peers_rotate_axis_angle": "rotate_rodrigues", "peers_rotate_fast": "rotate_fast",
              "peers_quaternion_to_euler_ZYX": "quaternion_to_euler_ZYX", "peers_matrix_to_euler_XYZ": "matrix_to_euler_XYZ"}
    print("\n| operation | float: rot / Eigen / glm | double: rot / Eigen / glm (worst regime) | "
          "long double: rot / Eigen / glm | double floor |")
    print("|---|---|---|---|---|")
    for op in peers:
        cells = []
        for s in ("float", "double", "long-double"):
            parts = []
            for alg in ("rot", "eigen", "glm"):
                k = (s, op, alg)
                if k not in regime:
                    parts.append("–")
                    continue
                c = fmt(worst[k])
                if s == "double":
                    c += f" ({regime[k]})"
                if nan[k]:
                    c += f", NaN {nan[k]}"
                parts.append(c)
            cells.append(" / ".join(parts))
        fk = ("double", op, "correctly-rounded")
        if fk not in regime:
            fk = ("double", shares.get(op, op), "correctly-rounded")
        floor = fmt(worst[fk]) if fk in regime else "–"
        print(f"| {op} | {cells[0]} | {cells[1]} | {cells[2]} | {floor} |")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "build/studies")
