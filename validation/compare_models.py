"""The EXUDYN data file against the two models: the paper's Eq. 7 (``appendage.Beam(EI, m)``) and
the same with the axial force of the accelerating deployment (``Beam(EI, m, axial_inertia=True)``).

    python validation/compare_models.py        # the numbers of the table in validation/README.md
    python validation/compare_models.py --tip-mass   # the same for the runs with a tip mass

Every number is relative to the peak of EXUDYN's extrapolated tip deflection, max_t |u|:
the largest difference from each model, the mesh uncertainty (the two extrapolations' difference),
the observed order of the three meshes, and each mesh's and extrapolation's difference from the
model EXUDYN agrees with. The data file is read by ``appendage.studies.exudyn.load``, which the
book's page "What the model leaves out" uses too.
"""

import argparse

import numpy as np

import appendage as ap
from appendage.studies import exudyn

MODES = 12  # the models' modes: 12 and 20 differ by < 2e-6 of the peak in these cases


def rows(data):
    """Per run of ``data`` (``exudyn.load``): its key, the largest difference from each model, the
    mesh uncertainty and observed order, and each mesh's and extrapolation's difference from the
    model EXUDYN agrees with, all relative to the peak of the finer extrapolation."""
    for name, run in data.runs.items():
        paper, axial = (ap.integrate(data.case(name, inertia), run.t, n=MODES).deflection
                        for inertia in (False, True))
        first, second = run.extrapolated
        peak = np.abs(second).max()
        to_paper, to_axial = (np.abs(second - x).max() / peak for x in (paper, axial))
        best = axial if to_axial <= to_paper else paper
        per_mesh = [np.abs(run.meshes[h] - best).max() / peak
                    for h in data.parameters["meshes_h_m"]]
        extrapolated = [np.abs(x - best).max() / peak for x in (first, second)]
        yield (name, to_paper, to_axial, run.uncertainty / peak, run.order, per_mesh,
               extrapolated)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tip-mass", action="store_true",
                        help=f"the runs with a point mass at the tip ({exudyn.TIP_DATA_FILE.name})")
    data = exudyn.load(exudyn.TIP_DATA_FILE if parser.parse_args().tip_mass else exudyn.DATA_FILE)
    h = data.parameters["meshes_h_m"]
    print(f"{data.date}, EXUDYN {data.versions['exudyn']}, tip mass "
          f"{data.parameters.get('tip_mass_kg', 0.0):g} kg")
    print("| case | paper's model | axial-inertia model | mesh uncertainty | observed order | "
          + " | ".join(f"h = 1/{1 / x:g} m" for x in h) + " | 2u(h/2) - u(h) | 2u(h/4) - u(h/2) |")
    print("|" + " --- |" * 10)
    for name, paper, axial, uncertainty, order, per_mesh, extrapolated in rows(data):
        print(f"| {name} | {paper:.2%} | {axial:.3%} | {uncertainty:.2%} | {order:.2f} | "
              + " | ".join(f"{x:.2%}" for x in per_mesh) + " | "
              + " | ".join(f"{x:.3%}" for x in extrapolated) + " |")


if __name__ == "__main__":
    main()
