#!/usr/bin/env python3
"""Regenerates tests/golden/fis/*.csv: evalfis vectors from an independent implementation,
Octave's fuzzy-logic-toolkit 0.4.6 (Debian packages octave, octave-fuzzy-logic-toolkit).

The toolkit deviates from MATLAB in a few places. The ORACLE is patched (never the engine):
this script copies the installed toolkit to a temporary folder and applies these patches to
the copy (each one is a plain text substitution, listed in PATCHES below):
  P1 are_mf_params.m: accept trimf a <= b <= c and trapmf a <= b <= c <= d (MATLAB accepts the
     shoulders of the thesis files, e.g. trapmf [0 0 12 12]); the MF formulas themselves are
     left alone (their IEEE Inf/NaN arithmetic already gives MATLAB's values at the shoulders).
  P2 eval_firing_strength.m: 'probor' as OR method (= the toolkit's algebraic_sum, a+b-ab).
  P3 probor.m added: 'probor' as aggregation method (1 - prod(1 - mu) over the rules).
  P4 defuzz.m centroid: sum(x.*mu)/sum(mu) as MATLAB, not trapz (which halves the end points).
  P5 defuzzify_output_mamdani.m: an output whose aggregated set is all zero gets the middle of
     its range (MATLAB) instead of NaN.
  P6 aggregate_output_sugeno.m: equal Sugeno output levels are summed whatever AggMethod says
     (MATLAB) - the toolkit applies AggMethod (max) to them.
  P7 is_input_matrix.m: inputs outside their range are evaluated as given (MATLAB warns and
     evaluates; the toolkit refuses). Distance > 12 m is the thesis's 'not all' region.

Usage: python3 tests/golden/make_fis_goldens.py [NAME...]   (from the project root; needs octave;
       NAMEs: only those systems)
"""
import csv, os, random, shutil, subprocess, sys, tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUT = os.path.join(ROOT, "tests", "golden", "fis")
TOOLKIT = "/usr/share/octave/packages/fuzzy-logic-toolkit-0.4.6"

PATCHES = [
    ("private/are_mf_params.m", "(params(1) < params(2)) && ...\n      (params(2) <= params(3)) && ...\n      (params(3) < params(4))",
     "(params(1) <= params(2)) && ...\n      (params(2) <= params(3)) && ...\n      (params(3) <= params(4))"),
    ("private/are_mf_params.m", "(params(1) < params(2)) && ...\n      (params(2) < params(3))",
     "(params(1) <= params(2)) && ...\n      (params(2) <= params(3))"),
    ("private/eval_firing_strength.m", "      case 'algebraic_sum'", "      case {'algebraic_sum', 'probor'}"),
    ("private/aggregate_output_sugeno.m", "switch (fis_aggmethod)\n        case 'sum'", "switch ('sum')\n        case 'sum'"),
    ("private/is_input_matrix.m", "x(i,j) >= range(1) && ...\n             x(i,j) <= range(2)))", "true))"),
    ("defuzz.m", "crisp_x = trapz (x, x.*y) / trapz (x, y);", "crisp_x = sum (x.*y) / sum (y);"),
    ("private/defuzzify_output_mamdani.m", "output(i) = defuzz (x, y, fis.defuzzMethod);",
     "if (sum (y) == 0)\n      output(i) = (range(1) + range(2)) / 2;\n    else\n      output(i) = defuzz (x, y, fis.defuzzMethod);\n    endif"),
]


def patch_toolkit(dst):
    shutil.copytree(TOOLKIT, dst)
    for rel, old, new in PATCHES:
        p = os.path.join(dst, rel)
        s = open(p).read()
        if old not in s:
            sys.exit(f"patch target not found in {rel}: {old[:60]!r}")
        open(p, "w").write(s.replace(old, new))
    with open(os.path.join(dst, "probor.m"), "w") as f:
        f.write("function z = probor (x, y)\n  if (nargin == 1)\n    z = 1 - prod (1 - x);\n  else\n    z = x + y - x .* y;\n  endif\nendfunction\n")
    return True


def read_fis_ranges(path):
    """Input names and ranges from a .fis (just enough to choose cases)."""
    ins, cur = [], None
    for line in open(path):
        line = line.strip().replace(" = ", "=").replace("= ", "=").replace(" =", "=")
        if line.startswith("%") or line.startswith("#"):
            continue
        if line.startswith("[Input"):
            cur = {}
            ins.append(cur)
        elif line.startswith("["):
            cur = None
        elif cur is not None and line.startswith("Name="):
            cur["name"] = line.split("=", 1)[1].strip("'")
        elif cur is not None and line.startswith("Range="):
            lo, hi = line.split("=", 1)[1].strip("[]").split()
            cur["range"] = (float(lo), float(hi))
    return ins


def thesis_cases(ins, n_random, rng):
    """Every MF breakpoint (and points just beside it), near-zero firing, no-rule cases."""
    special = {
        "Error1": [-200, -40, -18, -16, -14, -8, -2, -1.5, -1, -0.5, -0.01, 0, 0.01, 0.5, 1, 1.5, 2, 8, 14, 14.001, 16, 17.999, 18, 40, 179.9],
        "Error2": [-300, -45, -18, -15, -14, -7, -2, -1, -0.5, 0, 0.5, 1, 2, 7, 14, 15, 18, 45, 300],
        "Distance": [0, 1e-9, 0.5, 3, 6, 11.999, 12, 12.001, 15, 40],
        "YawError": [-0.5, -0.1, -0.05, -0.04, -0.03, -0.02, -0.01, 0, 0.01, 0.02, 0.03, 0.04, 0.07, 0.1, 0.5],
        "SpeedError": [-1, -0.12, -0.1, -0.07, -0.05, -0.04, -0.03, -0.02, -0.01, 0, 0.01, 0.02, 0.03, 0.05, 0.07, 0.12, 1],
        "Speed": [0, 20, 45, 80],
    }
    rows = []
    names = [v["name"] for v in ins]
    if len(ins) == 3:  # D1: the full grid of special values
        for a in special["Error1"]:
            for b in special["Error2"]:
                for c in special["Distance"]:
                    rows.append([a, b, c])
    else:
        for _ in range(4000):
            rows.append([rng.choice(special[n]) for n in names])
    for _ in range(n_random):
        row = []
        for v in ins:
            lo, hi = v["range"]
            if v["name"] == "Distance":
                row.append(round(rng.uniform(0, 20), 6))
            elif v["name"].startswith("Error"):
                row.append(round(rng.uniform(-60, 60) if rng.random() < 0.8 else rng.uniform(-359, 359), 6))
            else:
                row.append(round(rng.uniform(lo, hi), 6))
        rows.append(row)
    return names, rows


def random_cases(ins, n, rng):
    return [v["name"] for v in ins], [[round(rng.uniform(*v["range"]), 6) for v in ins] for _ in range(n)]


def run_octave(toolkit, fis_path, rows, points=101):
    with tempfile.TemporaryDirectory() as d:
        inp = os.path.join(d, "in.csv")
        outp = os.path.join(d, "out.csv")
        with open(inp, "w") as f:
            for r in rows:
                f.write(",".join(repr(float(x)) for x in r) + "\n")
        script = f"""
addpath('{toolkit}');
warning('off', 'all');
fis = readfis('{fis_path}');
x = dlmread('{inp}', ',');
y = zeros(rows(x), columns(fis.output));
for i = 1:rows(x)
  y(i, :) = evalfis(x(i, :), fis, {points});
end
fid = fopen('{outp}', 'w');
for i = 1:rows(y)
  fprintf(fid, '%s\\n', strjoin(arrayfun(@(v) sprintf('%.17g', v), y(i, :), 'UniformOutput', false), ','));
end
fclose(fid);
"""
        sp = os.path.join(d, "run.m")
        open(sp, "w").write(script)
        subprocess.run(["octave", "--no-gui", "--quiet", "--no-window-system", sp], check=True, capture_output=True, text=True)
        return [[float(v) for v in line.split(",")] for line in open(outp).read().split("\n") if line]


def main():
    rng = random.Random(20261214)
    os.makedirs(OUT, exist_ok=True)
    with tempfile.TemporaryDirectory() as d:
        tk = os.path.join(d, "toolkit")
        patch_toolkit(tk)
        systems = [
            ("path_2dof", os.path.join(ROOT, "../shared/fis/path_2dof_octnames.fis"), "thesis", 2000),
            ("yaw_control", os.path.join(ROOT, "../shared/fis/yaw_control_octnames.fis"), "thesis", 2000),
            ("mamdani_tip_calculator", os.path.join(TOOLKIT, "mamdani_tip_calculator.fis"), "random", 500),
            ("sugeno_tip_calculator", os.path.join(TOOLKIT, "sugeno_tip_calculator.fis"), "random", 500),
            ("linear_tip_calculator", os.path.join(TOOLKIT, "linear_tip_calculator.fis"), "random", 500),
            ("cubic_approximator", os.path.join(TOOLKIT, "cubic_approximator.fis"), "random", 500),
            ("investment_portfolio", os.path.join(TOOLKIT, "investment_portfolio.fis"), "random", 500),
            ("heart_disease_risk", os.path.join(TOOLKIT, "heart_disease_risk.fis"), "random", 500),
            # the clean form of tests/golden/matlab_formats/*.fis (older MATLAB layouts)
            ("matlab_formats", os.path.join(ROOT, "tests/golden/matlab_formats/clean.fis"), "random", 300),
        ]
        # systems named on the command line only (the cases of the others are still drawn, in
        # order, so that every system's cases stay what they were)
        only = set(sys.argv[1:])
        for name, path, kind, n in systems:
            ins = read_fis_ranges(path)
            names, rows = thesis_cases(ins, n, rng) if kind == "thesis" else random_cases(ins, n, rng)
            if only and name not in only:
                continue
            try:
                outs = run_octave(tk, path, rows)
            except subprocess.CalledProcessError as e:
                print(f"{name}: octave failed: {e.stderr.strip()[-300:]}")
                continue
            shutil.copy(path, os.path.join(OUT, name + ".fis"))
            with open(os.path.join(OUT, name + ".csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(names + [f"out{j + 1}" for j in range(len(outs[0]))])
                for r, o in zip(rows, outs):
                    w.writerow([repr(float(x)) for x in r] + [repr(v) for v in o])
            print(f"{name}: {len(rows)} cases")


if __name__ == "__main__":
    main()
