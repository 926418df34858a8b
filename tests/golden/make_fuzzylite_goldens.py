#!/usr/bin/env python3
"""Second golden witness for the fuzzy engine: Debian's fuzzylite 6.0 (C++), independent of the
Octave toolkit that made tests/golden/fis/*.csv.

fuzzylite agrees with MATLAB where this script sets it up to:
- the .fis files are translated here into fuzzylite's FLL (fuzzylite's own .fis importer merges
  term names such as 'High+' and 'High-' into one, which breaks the rules), every term renamed
  t1..tn, rules written out by name, 'not' for negated antecedents, weights as 'with w';
- its centroid samples `resolution` interval MIDPOINTS of the output range where MATLAB sums
  over 101 points including both ends: each output range is widened by half a MATLAB step at
  both ends and the resolution set to 101, so that fuzzylite's midpoints are MATLAB's points;
- where no rule fires fuzzylite returns nan (MATLAB: the middle of the range): those rows are
  written as nan and the test checks that our engine reports no rule there.
Inputs: the Octave golden inputs (tests/golden/fis/NAME.csv), every row.
Output: tests/golden/fuzzylite/NAME.csv (inputs, then fuzzylite's outputs, 15 decimals).

    python3 tests/golden/make_fuzzylite_goldens.py     (needs the `fuzzylite` binary)
"""
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.join(HERE, "fis")
OUT = os.path.join(HERE, "fuzzylite")
# the systems whose semantics fuzzylite shares (D1, D2, and toolkit examples with min/max/prod
# connectives; the ones with Octave-only einstein operators are left out)
SYSTEMS = ["path_2dof", "yaw_control", "mamdani_tip_calculator", "linear_tip_calculator", "cubic_approximator"]
POINTS = 101  # MATLAB's default number of output samples

MF = {
    "trimf": "Triangle",
    "trapmf": "Trapezoid",
    "gaussmf": "Gaussian",
    "gauss2mf": "GaussianProduct",
    "gbellmf": "Bell",
    "sigmf": "Sigmoid",
    "dsigmf": "SigmoidDifference",
    "psigmf": "SigmoidProduct",
    "pimf": "PiShape",
    "smf": "SShape",
    "zmf": "ZShape",
    "constant": "Constant",
    "linear": "Linear",
}
AND = {"min": "Minimum", "prod": "AlgebraicProduct"}
OR = {"max": "Maximum", "probor": "AlgebraicSum"}
IMP = {"min": "Minimum", "prod": "AlgebraicProduct"}
AGG = {"max": "Maximum", "sum": "UnboundedSum", "probor": "AlgebraicSum"}
DEFUZZ = {"centroid": "Centroid", "wtaver": "WeightedAverage", "wtsum": "WeightedSum"}


def parse_fis(text):
    """A minimal reader of MATLAB .fis text: sections of key=value, MF lines, rule lines."""
    sections, cur = [], None
    for raw in text.splitlines():
        line = raw.strip()
        if not line or line.startswith(("%", "#")):
            continue
        m = re.match(r"^\[(\w+)\]$", line)
        if m:
            cur = {"_name": m.group(1), "_lines": []}
            sections.append(cur)
            continue
        cur["_lines"].append(line)
    fis = {"inputs": [], "outputs": [], "rules": []}
    for sec in sections:
        name = sec["_name"]
        if name == "Rules":
            for line in sec["_lines"]:
                m = re.match(r"^([-\d\s.]+),([-\d\s.]+)\(([\d.eE+-]+)\)\s*:\s*(\d)$", line)
                if not m:
                    raise ValueError(f"rule line not understood: {line}")
                fis["rules"].append(
                    (
                        [int(float(v)) for v in m.group(1).split()],
                        [int(float(v)) for v in m.group(2).split()],
                        float(m.group(3)),
                        int(m.group(4)),
                    )
                )
            continue
        kv, terms = {}, []
        for line in sec["_lines"]:
            m = re.match(r"^MF(\d+)\s*=\s*'([^']*)'\s*:\s*'(\w+)'\s*,\s*\[([^\]]*)\]$", line)
            if m:
                terms.append((m.group(2), m.group(3), [float(v) for v in m.group(4).split()]))
                continue
            k, v = line.split("=", 1)
            kv[k.strip()] = v.strip().strip("'")
        if name == "System":
            fis["system"] = kv
        else:
            var = {"name": kv["Name"], "range": [float(v) for v in kv["Range"].strip("[]").split()], "terms": terms}
            fis["inputs" if name.startswith("Input") else "outputs"].append(var)
    return fis


def ident(name, used):
    base = re.sub(r"[^A-Za-z0-9_]", "_", name) or "v"
    if base[0].isdigit():
        base = "v" + base
    out, k = base, 2
    while out in used:
        out, k = f"{base}_{k}", k + 1
    used.add(out)
    return out


def term_params(kind, p):
    # fuzzylite's parameter order where it differs from MATLAB's
    if kind == "gaussmf":  # [sigma c] -> Gaussian mean sd
        return [p[1], p[0]]
    if kind == "gauss2mf":  # [s1 c1 s2 c2] -> GaussianProduct m1 s1 m2 s2
        return [p[1], p[0], p[3], p[2]]
    if kind == "gbellmf":  # [a b c] -> Bell center width slope
        return [p[2], p[0], p[1]]
    if kind == "sigmf":  # [a c] -> Sigmoid inflection slope
        return [p[1], p[0]]
    if kind == "dsigmf":  # [a1 c1 a2 c2] -> SigmoidDifference left rising falling right
        return [p[1], p[0], p[2], p[3]]
    if kind == "psigmf":  # [a1 c1 a2 c2] -> SigmoidProduct left rising falling right
        return [p[1], p[0], p[2], p[3]]
    return p


def to_fll(fis):
    s = fis["system"]
    sugeno = s.get("Type", "mamdani").lower() == "sugeno"
    used = set()
    lines = ["Engine: witness"]
    in_names = []
    for v in fis["inputs"]:
        n = ident(v["name"], used)
        in_names.append(n)
        lines += [f"InputVariable: {n}", "  enabled: true", f"  range: {v['range'][0]!r} {v['range'][1]!r}", "  lock-range: false"]
        for k, (_, kind, p) in enumerate(v["terms"]):
            lines.append(f"  term: t{k + 1} {MF[kind]} " + " ".join(repr(x) for x in term_params(kind, p)))
    out_names = []
    for v in fis["outputs"]:
        n = ident(v["name"], used)
        out_names.append(n)
        lo, hi = v["range"]
        if sugeno:
            rng, defz = (lo, hi), f"{DEFUZZ[s['DefuzzMethod']]} Automatic"
            agg = "none"
        else:
            h = (hi - lo) / (POINTS - 1)
            rng, defz = (lo - h / 2, hi + h / 2), f"Centroid {POINTS}"
            agg = AGG[s["AggMethod"]]
        lines += [
            f"OutputVariable: {n}",
            "  enabled: true",
            f"  range: {rng[0]!r} {rng[1]!r}",
            "  lock-range: false",
            f"  aggregation: {agg}",
            f"  defuzzifier: {defz}",
            "  default: nan",
            "  lock-previous: false",
        ]
        for k, (_, kind, p) in enumerate(v["terms"]):
            lines.append(f"  term: t{k + 1} {MF[kind]} " + " ".join(repr(x) for x in term_params(kind, p)))
    lines += [
        "RuleBlock: rules",
        "  enabled: true",
        f"  conjunction: {AND[s['AndMethod']]}",
        f"  disjunction: {OR[s['OrMethod']]}",
        f"  implication: {'none' if sugeno else IMP[s['ImpMethod']]}",
        "  activation: General",
    ]
    for ante, cons, w, conn in fis["rules"]:
        parts = []
        for i, t in enumerate(ante):
            if t != 0:
                parts.append(f"{in_names[i]} is {'not ' if t < 0 else ''}t{abs(t)}")
        then = []
        for j, t in enumerate(cons):
            if t != 0:
                if t < 0:
                    raise ValueError("negated consequents are not written (no fuzzylite equivalent)")
                then.append(f"{out_names[j]} is t{t}")
        op = " or " if conn == 2 else " and "
        lines.append(f"  rule: if {op.join(parts)} then {' and '.join(then)} with {w!r}")
    return "\n".join(lines) + "\n", in_names, out_names


def main():
    os.makedirs(OUT, exist_ok=True)
    for name in SYSTEMS:
        with open(os.path.join(SRC, f"{name}.fis")) as f:
            fis = parse_fis(f.read())
        fll, in_names, out_names = to_fll(fis)
        n_in = len(in_names)
        with open(os.path.join(SRC, f"{name}.csv")) as f:
            rows = [line.strip().split(",")[:n_in] for line in f.read().splitlines()[1:] if line.strip()]
        with tempfile.TemporaryDirectory() as tmp:
            fll_path = os.path.join(tmp, "engine.fll")
            with open(fll_path, "w") as f:
                f.write(fll)
            fld_in = os.path.join(tmp, "inputs.fld")
            with open(fld_in, "w") as f:
                f.write(" ".join(in_names) + "\n")
                for r in rows:
                    f.write(" ".join(r) + "\n")
            fld_out = os.path.join(tmp, "out.fld")
            subprocess.run(
                ["fuzzylite", "-i", fll_path, "-if", "fll", "-of", "fld", "-d", fld_in, "-o", fld_out, "-decimals", "15", "-dheader", "false", "-dinputs", "false"],
                check=True,
            )
            with open(fld_out) as f:
                outs = [line.split() for line in f.read().splitlines() if line.strip()]
        if len(outs) != len(rows):
            sys.exit(f"{name}: fuzzylite gave {len(outs)} rows for {len(rows)} inputs")
        with open(os.path.join(OUT, f"{name}.csv"), "w") as f:
            f.write(",".join([v["name"] for v in fis["inputs"]] + [f"out{j + 1}" for j in range(len(out_names))]) + "\n")
            for r, o in zip(rows, outs):
                f.write(",".join(r + o) + "\n")
        with open(os.path.join(OUT, f"{name}.fll"), "w") as f:
            f.write(fll)
        print(f"{name}: {len(rows)} rows")


if __name__ == "__main__":
    main()
