#!/usr/bin/env python3
"""Our FLL exports as fuzzylite reads them: for each system, `handsim fis convert --to fll`
writes tests/golden/fll/NAME.fll, and Debian's fuzzylite 6.0 reads that file and writes it back
as MATLAB .fis (tests/golden/fll/NAME.fuzzylite.fis, 15 decimals). tests/fis_fll.rs checks that
the committed .fll is what we write now and that fuzzylite's .fis is the original system.

    python3 tests/golden/make_fll_goldens.py     (from the project root; needs target/release/handsim
                                                  and the `fuzzylite` binary)
"""
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
OUT = os.path.join(ROOT, "tests", "golden", "fll")
BIN = os.path.join(ROOT, "target", "release", "handsim")
# the thesis's systems and the Sugeno and Mamdani examples of the Octave goldens
SYSTEMS = {
    "path_2dof": "presets/fis/path-2dof.fis",
    "yaw_control": "presets/fis/yaw-control.fis",
    "mamdani_tip_calculator": "tests/golden/fis/mamdani_tip_calculator.fis",
    "linear_tip_calculator": "tests/golden/fis/linear_tip_calculator.fis",
    "cubic_approximator": "tests/golden/fis/cubic_approximator.fis",
}


def main():
    os.makedirs(OUT, exist_ok=True)
    for name, src in SYSTEMS.items():
        fll = os.path.join(OUT, name + ".fll")
        subprocess.run([BIN, "fis", "convert", os.path.join(ROOT, src), "--to", "fll", "--out", fll], check=True)
        out = os.path.join(OUT, name + ".fuzzylite.fis")
        subprocess.run(["fuzzylite", "-i", fll, "-if", "fll", "-of", "fis", "-o", out, "-decimals", "15"], check=True)
        print(f"{name}: {fll} read by fuzzylite into {out}")


if __name__ == "__main__":
    main()
