"""A peer check of the deploying cantilever with EXUDYN, a geometrically exact multibody code.

ANCF cable elements (``ObjectANCFCable2D``) are pushed through a clamp that the material slides
through (``ObjectJointSliding2D`` with ``useClassicalFormulation=True, constrainRotation=True`` at
x = 0); the stowed end is driven along the prescribed L(t) (``ObjectConnectorCoordinate`` with an
``offsetUserFunction``). Each case runs on three meshes h, h/2, h/4; EXUDYN's error is first order
in h (the clamp sits inside a cubic element), so the tip deflection is extrapolated to h -> 0 by
Richardson, 2 u_{h/2} - u_h and 2 u_{h/4} - u_{h/2}; their difference is the mesh uncertainty.

    python validation/exudyn_deployment.py                   # every case and mesh -> the JSON file
    python validation/exudyn_deployment.py --case uniform --mesh 0 --output run.json   # one run
    python validation/exudyn_deployment.py --tip-mass     # TIP_CASES with TIP_MASS at the tip

With ``--tip-mass`` a point mass rides on the free end (``ObjectMassPoint2D`` on its own node,
its x and y tied to the end node's by ``ObjectConnectorCoordinate``): the check of the tip
body's terms, written to exudyn_tip_mass.json.

See validation/README.md for the model, the initial condition and the run time.
"""

import argparse
import datetime
import json
import platform
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import cumulative_trapezoid

import appendage as ap

HERE = Path(__file__).resolve().parent
DATA_FILE = HERE / "exudyn_deployment.json"
TIP_DATA_FILE = HERE / "exudyn_tip_mass.json"

# The soft beam and its deployment from L0 to L_END.
EI = 1.0                 # bending stiffness, N m²
M = 1.0                  # mass per length, kg/m
L0, L_END = 2.0, 6.0     # deployed length at t = 0 and at t_end, m
STOWED = 4.5             # stowed length at t = 0 (behind the clamp), m; 0.5 m are left at t_end
EA = 1e5                 # axial stiffness, N: strains of the axial inertia load stay below 1e-5
AXIAL_DAMPING = 0.04     # s: axial damping = 0.04 s × EA, damps the start-up axial waves
AMPLITUDE = 0.01         # f_1(0) = a: tip deflection 2a/√L0 = 0.014 m at L0 = 2 m (0.7 % of L)

# The three meshes h, h/2, h/4 (element length, m) and the time integration.
MESHES = (1 / 16, 1 / 32, 1 / 64)
STEP = 1e-3              # largest time step of generalized-α, s
SPECTRAL_RADIUS = 0.8    # generalized-α ρ∞ (< 1 for index-3 constraints)
NEWTON_TOLERANCE = 1e-6  # relative and absolute Newton tolerances (tip changes below 1e-7 of peak)
OUTPUT_POINTS = 401      # output times per case, uniformly over [0, t_end]
TIP_MASS = 1.0           # kg, the --tip-mass runs' point mass: M/(mL) = 0.5 at L0, 1/6 at L_END
TIP_CASES = ("uniform", "exponential_0.05")


def _schedules():
    exponential = {f"exponential_{b:g}": ap.Exponential(L0, b) for b in (0.02, 0.05, 0.1)}
    return {
        "uniform": ap.Uniform(L0, 0.25),
        **exponential,
        "square_linear": ap.SquareLinear(L0, (L_END**2 - L0**2) / 32.0),  # L = sqrt(4 + t)
    }


SCHEDULES = _schedules()


def end_time(schedule):
    """The time at which ``schedule`` reaches L_END."""
    if isinstance(schedule, ap.Uniform):
        return (L_END - schedule.L0) / schedule.V
    if isinstance(schedule, ap.Exponential):
        return float(np.log(L_END / schedule.L0) / schedule.rate_constant)
    return (L_END**2 - schedule.L0**2) / schedule.c


def describe(schedule):
    """The length law and its parameters, for the data file."""
    if isinstance(schedule, ap.Uniform):
        return {"law": "Uniform", "formula": "L = L0 + V t", "L0": schedule.L0, "V": schedule.V}
    if isinstance(schedule, ap.Exponential):
        return {"law": "Exponential", "formula": "L = L0 exp(b t)", "L0": schedule.L0,
                "b": schedule.rate_constant}
    return {"law": "SquareLinear", "formula": "L = sqrt(L0^2 + c t)", "L0": schedule.L0,
            "c": schedule.c}


def initial_state(schedule, X):
    """Initial nodal coordinates and velocities (x, y, x', y' as displacements from the straight
    reference) under ``schedule``, for nodes at the reference positions ``X`` (arc length from
    the clamp).

    The deployed part (0 <= X <= L0) carries the shape u = a L0^(-1/2) φ̂_1(X/L0) of Eq. 5a with
    f = (a, 0, 0, ...) and, at fixed ξ = y/L, ḟ = 0: the material point at y moves transversely at
    ∂u/∂t|_y + L̇ ∂u/∂y = a L^(-1/2) (L̇/L) [(1 - ξ) φ̂_1'(ξ) - φ̂_1(ξ)/2]. The beam is placed
    without stretching it (|r'| = 1, x foreshortened by ∫(1 - cos θ)), so that no axial wave starts;
    every node moves axially at L̇(0) less the foreshortening rate. The stowed part is straight.
    """
    rate = float(schedule.rate(0.0))
    deployed = X > 1e-12
    xi = np.clip(X / L0, 0.0, 1.0)
    shape = [ap.cantilever_shape(1, xi, k) for k in (0, 1, 2)]
    u = np.where(deployed, AMPLITUDE * L0**-0.5 * shape[0], 0.0)
    du = np.where(deployed, AMPLITUDE * L0**-1.5 * shape[1], 0.0)
    v = np.where(deployed, AMPLITUDE * L0**-0.5 * rate / L0
                 * ((1 - xi) * shape[1] - 0.5 * shape[0]), 0.0)
    # ∂v/∂X at the clamp node (X = 0) is the deployed side's: that node moves out of the clamp.
    dv = np.where(X > -1e-12, AMPLITUDE * L0**-1.5 * rate / L0
                  * ((1 - xi) * shape[2] - 1.5 * shape[1]), 0.0)
    # Foreshortening F(X) = ∫ (1 - cos θ) and its rate ∫ u' v' / cos θ, on a fine grid.
    fine = np.linspace(0.0, L0, 4001)
    xf = fine / L0
    du_f = AMPLITUDE * L0**-1.5 * ap.cantilever_shape(1, xf, 1)
    dv_f = AMPLITUDE * L0**-1.5 * rate / L0 * ((1 - xf) * ap.cantilever_shape(1, xf, 2)
                                               - 1.5 * ap.cantilever_shape(1, xf, 1))
    cos_f = np.sqrt(1 - du_f**2)
    shortening = np.where(deployed, np.interp(
        X, fine, cumulative_trapezoid(1 - cos_f, fine, initial=0.0)), 0.0)
    shortening_rate = np.where(deployed, np.interp(
        X, fine, cumulative_trapezoid(du_f * dv_f / cos_f, fine, initial=0.0)), 0.0)
    cos = np.sqrt(1 - du**2)
    coordinates = np.column_stack([-shortening, u, cos - 1, du])
    velocities = np.column_stack([rate - shortening_rate, v, -du * dv / cos, dv])
    return coordinates, velocities


def simulate(schedule, t_end, h, tip_mass=0.0):
    """Tip deflection y(t) of the EXUDYN model at OUTPUT_POINTS times on [0, t_end], element
    length ``h``, with a point mass ``tip_mass`` (kg) at the free end if it is not 0. Returns
    (times, tip deflection, CPU seconds)."""
    import exudyn as exu
    from exudyn.itemInterface import (
        MarkerBodyCable2DCoordinates,
        MarkerBodyRigid,
        MarkerNodeCoordinate,
        NodeGenericData,
        NodePoint2D,
        NodePoint2DSlope1,
        NodePointGround,
        ObjectANCFCable2D,
        ObjectConnectorCoordinate,
        ObjectGround,
        ObjectJointSliding2D,
        ObjectMassPoint2D,
        SensorNode,
    )

    system = exu.SystemContainer()
    mbs = system.AddSystem()
    ground = mbs.AddObject(ObjectGround(referencePosition=[0, 0, 0]))
    ground_node = mbs.AddNode(NodePointGround(referenceCoordinates=[0, 0, 0]))
    ground_coordinate = mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=ground_node, coordinate=0))

    n_elements = round((STOWED + L0) / h)
    n_stowed = round(STOWED / h)
    X = -STOWED + h * np.arange(n_elements + 1)
    coordinates, velocities = initial_state(schedule, X)
    nodes = [mbs.AddNode(NodePoint2DSlope1(referenceCoordinates=[x, 0, 1, 0],
                                           initialCoordinates=list(q), initialVelocities=list(v)))
             for x, q, v in zip(X, coordinates, velocities, strict=True)]
    cables = [mbs.AddObject(ObjectANCFCable2D(
        length=h, massPerLength=M, bendingStiffness=EI, axialStiffness=EA,
        axialDamping=AXIAL_DAMPING * EA, nodeNumbers=[nodes[i], nodes[i + 1]]))
        for i in range(n_elements)]

    # The stowed end: x driven to L(t) - L0, y and the slope's y held at zero.
    def offset(mbs, t, item, value):
        return float(schedule.length(t)) - L0

    def offset_rate(mbs, t, item, value):
        return float(schedule.rate(t))

    def end_marker(k):
        return mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=nodes[0], coordinate=k))

    mbs.AddObject(ObjectConnectorCoordinate(markerNumbers=[ground_coordinate, end_marker(0)],
                                            offsetUserFunction=offset,
                                            offsetUserFunction_t=offset_rate))
    for k in (1, 3):
        mbs.AddObject(ObjectConnectorCoordinate(markerNumbers=[ground_coordinate, end_marker(k)]))

    # The clamp at x = 0: position and slope of the material passing through it.
    clamp = mbs.AddMarker(MarkerBodyRigid(bodyNumber=ground, localPosition=[0, 0, 0]))
    sliding = [mbs.AddMarker(MarkerBodyCable2DCoordinates(bodyNumber=c)) for c in cables]
    data = mbs.AddNode(NodeGenericData(initialCoordinates=[n_stowed, STOWED],
                                       numberOfDataCoordinates=2))
    mbs.AddObject(ObjectJointSliding2D(
        markerNumbers=[clamp, sliding[n_stowed]], slidingMarkerNumbers=sliding,
        slidingMarkerOffsets=[h * i for i in range(n_elements)], nodeNumber=data,
        useClassicalFormulation=True, constrainRotation=True))
    if tip_mass:  # a point mass on its own node, its x and y tied to the free end's
        body = mbs.AddNode(NodePoint2D(referenceCoordinates=[X[-1], 0],
                                       initialCoordinates=list(coordinates[-1, :2]),
                                       initialVelocities=list(velocities[-1, :2])))
        mbs.AddObject(ObjectMassPoint2D(mass=tip_mass, nodeNumber=body))
        for k in (0, 1):
            mbs.AddObject(ObjectConnectorCoordinate(markerNumbers=[
                mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=nodes[-1], coordinate=k)),
                mbs.AddMarker(MarkerNodeCoordinate(nodeNumber=body, coordinate=k))]))
    tip = mbs.AddSensor(SensorNode(nodeNumber=nodes[-1], storeInternal=True,
                                   outputVariableType=exu.OutputVariableType.Position))
    mbs.Assemble()

    intervals = OUTPUT_POINTS - 1
    steps = intervals * int(np.ceil(t_end / intervals / STEP))  # whole steps between outputs
    settings = exu.SimulationSettings()
    settings.timeIntegration.endTime = t_end
    settings.timeIntegration.numberOfSteps = steps
    settings.timeIntegration.adaptiveStep = False
    settings.timeIntegration.verboseMode = 0
    settings.timeIntegration.generalizedAlpha.spectralRadius = SPECTRAL_RADIUS
    settings.timeIntegration.newton.useModifiedNewton = True
    settings.timeIntegration.newton.relativeTolerance = NEWTON_TOLERANCE
    settings.timeIntegration.newton.absoluteTolerance = NEWTON_TOLERANCE
    settings.linearSolver.solverType = exu.LinearSolverType.EigenSparse
    settings.solution.file.write = False
    settings.solution.sensors.writePeriod = t_end / intervals
    settings.show.statistics = False

    start = time.process_time()
    mbs.SolveDynamic(settings)
    cpu = time.process_time() - start
    stored = mbs.GetSensorStoredData(tip)
    times = np.linspace(0.0, t_end, OUTPUT_POINTS)
    if stored.shape[0] != OUTPUT_POINTS or np.abs(stored[:, 0] - times).max() > STEP / 10:
        raise RuntimeError(f"EXUDYN wrote {stored.shape[0]} outputs, not at the {OUTPUT_POINTS} "
                           f"requested times")
    return times, stored[:, 2], cpu


def versions():
    import exudyn as exu
    import scipy

    return {"exudyn": exu.__version__, "numpy": np.__version__, "scipy": scipy.__version__,
            "python": platform.python_version(), "platform": platform.platform()}


def richardson(tips):
    """First-order extrapolations 2 u_{h/2} - u_h and 2 u_{h/4} - u_{h/2}; the mesh uncertainty
    max |difference| and the observed order log2(max|u_h - u_{h/2}| / max|u_{h/2} - u_{h/4}|)."""
    u = [np.asarray(tip) for tip in tips]
    extrapolated = [2 * u[1] - u[0], 2 * u[2] - u[1]]
    order = np.log2(np.abs(u[0] - u[1]).max() / np.abs(u[1] - u[2]).max())
    return extrapolated, float(np.abs(extrapolated[1] - extrapolated[0]).max()), float(order)


def parameters(tip_mass):
    return {
        "tip_mass_kg": tip_mass,
        "EI_N_m2": EI, "m_kg_per_m": M, "L0_m": L0, "L_end_m": L_END,
        "stowed_length_m": STOWED, "EA_N": EA, "axial_damping_N_s": AXIAL_DAMPING * EA,
        "amplitude_a": AMPLITUDE, "meshes_h_m": list(MESHES), "time_step_s": STEP,
        "spectral_radius": SPECTRAL_RADIUS, "newton_tolerance": NEWTON_TOLERANCE,
        "output_points": OUTPUT_POINTS,
    }


MODEL = {
    "element": "ObjectANCFCable2D (planar ANCF Euler-Bernoulli cable, cubic Hermite, 2 nodes "
               "NodePoint2DSlope1), uniform element length h over the stowed and deployed beam",
    "clamp": "ObjectJointSliding2D(useClassicalFormulation=True, constrainRotation=True) between "
             "a ground MarkerBodyRigid at x = 0 and the cable elements: position and slope of "
             "the material at the clamp held, zero axial force",
    "driven_end": "stowed end node: x displacement = L(t) - L0 by ObjectConnectorCoordinate with "
                  "offsetUserFunction (and offsetUserFunction_t), y and slope y held at zero",
    "solver": "generalized-alpha (index 3), constant step, modified Newton, EigenSparse",
    "tip_deflection": "y coordinate of the free end node (material arc length L(t) from the clamp)",
}

INITIAL_CONDITION = {
    "modal_f0": f"[{AMPLITUDE:g}, 0, 0, ...]",
    "modal_fdot0": "[0, 0, 0, ...]",
    "statement": (
        "EXUDYN starts from u(y, 0) = a L0^(-1/2) phi_1(y/L0) (Eq. 5a with f = [a, 0, 0, ...]) "
        "and the material transverse velocity du/dt|_y + Ldot du/dy = a L0^(-1/2) (Ldot/L0) "
        "[(1 - xi) phi_1'(xi) - phi_1(xi)/2], which is Eq. 5a differentiated with f held, i.e. "
        "the paper's fdot = 0 (fdot at fixed xi = y/L). So appendage.Case(system, schedule, "
        "f0=[a, 0, ...], fdot0=[0, ...]) is the same initial state, no projection needed. The "
        "beam is placed unstretched (|r'| = 1, x foreshortened), axial velocity Ldot(0) less the "
        "foreshortening rate; the stowed part is straight and moves at Ldot(0)."),
}


def run(names, mesh_indices, output, tip_mass=0.0):
    wall = time.time()
    cases = {}
    for name in names:
        schedule = SCHEDULES[name]
        t_end = end_time(schedule)
        entry = {"schedule": describe(schedule), "t_end_s": t_end, "t_s": None,
                 "length_m": None, "tip_deflection_m": {}, "cpu_s": {}}
        for k in mesh_indices:
            h = MESHES[k]
            times, tip, cpu = simulate(schedule, t_end, h, tip_mass)
            entry["t_s"] = times.tolist()
            entry["length_m"] = schedule.length(times).tolist()
            entry["tip_deflection_m"][f"{h:g}"] = tip.tolist()
            entry["cpu_s"][f"{h:g}"] = round(cpu, 1)
            print(f"{name:18s} h = {h:<8g} {cpu:7.1f} s CPU", flush=True)
        if len(mesh_indices) == len(MESHES):
            extrapolated, uncertainty, order = richardson(
                [entry["tip_deflection_m"][f"{h:g}"] for h in MESHES])
            entry["extrapolated_m"] = {
                f"2u({MESHES[1]:g}) - u({MESHES[0]:g})": extrapolated[0].tolist(),
                f"2u({MESHES[2]:g}) - u({MESHES[1]:g})": extrapolated[1].tolist()}
            entry["mesh_uncertainty_m"] = uncertainty
            entry["observed_order"] = order
        cases[name] = entry
    record = {
        "title": "EXUDYN check of the deploying cantilever" + (
            f" with a {tip_mass:g} kg point mass at its tip" if tip_mass else "")
                 + ": tip deflection on three meshes and its first-order extrapolation to zero "
                   "element length",
        "command": " ".join(["python", "validation/exudyn_deployment.py", *sys.argv[1:]]),
        "date": datetime.date.today().isoformat(),
        "versions": versions(),
        "complete": (set(names) == set(TIP_CASES if tip_mass else SCHEDULES)
                     and len(mesh_indices) == len(MESHES)),
        "wall_time_s": round(time.time() - wall, 1),
        "parameters": parameters(tip_mass),
        "model": MODEL,
        "initial_condition": INITIAL_CONDITION,
        "extrapolation": "Richardson for first-order error: 2 u_{h/2} - u_h and 2 u_{h/4} - "
                         "u_{h/2}; mesh_uncertainty_m = max_t of their difference",
        "cases": cases,
    }
    output.write_text(json.dumps(record, indent=1) + "\n")
    print(f"wrote {output} ({record['wall_time_s']:.0f} s)")
    return record


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--case", choices=list(SCHEDULES), action="append",
                        help="run this case only (repeatable; default: every case)")
    parser.add_argument("--mesh", type=int, choices=range(len(MESHES)), action="append",
                        help="run this mesh only, 0 = h = 1/16 m, 1 = h/2, 2 = h/4 (repeatable)")
    parser.add_argument("--coarse", action="store_true", help="the coarsest mesh only (--mesh 0)")
    parser.add_argument("--tip-mass", action="store_true",
                        help=f"a {TIP_MASS:g} kg point mass at the tip, the cases "
                             f"{', '.join(TIP_CASES)} (default file {TIP_DATA_FILE.name})")
    parser.add_argument("--output", type=Path,
                        help=f"the JSON file to write (default {DATA_FILE.name}, only for a "
                             f"complete run)")
    args = parser.parse_args(argv)
    every, default = (TIP_CASES, TIP_DATA_FILE) if args.tip_mass else (SCHEDULES, DATA_FILE)
    names = args.case or list(every)
    meshes = sorted(set(args.mesh or ([0] if args.coarse else range(len(MESHES)))))
    complete = set(names) == set(every) and len(meshes) == len(MESHES)
    if args.output is None and not complete:
        parser.error("a partial run (--case, --mesh or --coarse) needs --output, so that it does "
                     f"not overwrite {default.name}")
    run(names, meshes, args.output or default, TIP_MASS if args.tip_mass else 0.0)


if __name__ == "__main__":
    main()
