"""The flying yacht flown by yacht_pid through fmpy, name to name: the closed loop of paper 002
(Fig. 4), used by examples/flying_yacht_paper.py, the tests and the benchmark.

Coupling: at each communication point the yacht's attitude and height go to the controller, its six
forces back to the yacht, then both step (the controller's outputs feed through, so the forces
belong to the same sample). With G_delta = -1 (the paper's open loop) the controller gives zero
forces and the yacht's appendages are locked (lock_appendages)."""

import math
import time

import numpy as np

from sim import Slave

KNOT = 1852.0 / 3600.0
DEG = math.pi / 180.0
MEASURED = ("phi", "theta", "psi", "z_e")
FORCES = ("f_foil1", "f_foil2", "f_foil3", "f_foil4", "f_rud1", "f_rud2")
DELTAS = ("delta_foil1", "delta_foil2", "delta_foil3", "delta_foil4", "delta_rud1", "delta_rud2")
CALM_TARGET = (0.0, 0.25 * DEG, 0.0, -1.20)
ROUGH_TARGET = (5.0 * DEG, 0.25 * DEG, 45.0 * DEG, -1.00)
# Paper 002 section 6.2: depth 10 m, "amplitude" A_w = 25 cm, which section 3.5 (L1163) defines as the
# wave's height and eqs. (36), (38) use as A_w / 2: an elevation amplitude of 0.125 m (ROUGH_SEA_025,
# the word read as an amplitude, is the sensitivity case); wavelength 15 x (9.68 - 2.53) = 107.25 m
# (period 11.42 s at 10 m), the paper's phase (+omega t: towards -x, a head sea).
ROUGH_SEA = {"wave_model": 1, "wave_amplitude": 0.125, "wave_period": 11.42, "water_depth": 10.0, "wave_direction": math.pi}
ROUGH_SEA_025 = {**ROUGH_SEA, "wave_amplitude": 0.25}
OUTPUTS = ("x", "y", "z_e", "phi", "theta", "psi", "speed", *DELTAS, "resistance", "lift_total", "wetted_surface", "immersed_hull")


def deviation(x, target):
    """Eq. (39), max |(X - X_d) / X_d| over the components, relative to the target for every
    component whose target is not zero (phi and psi in rough water included); absolute (rad) where
    the target is zero (phi, psi in calm water), which eq. (39) leaves undefined (reading guide B.6)."""
    return max(abs(v - d) / abs(d) if d != 0.0 else abs(v - d) for v, d in zip(x, target))


def run(speed_kn, g_delta, target=CALM_TARGET, t_end=25.0, steps=10000, yacht_params=None, sea=None, record_every=10, timing=None):
    """One closed (or open, g_delta < 0) loop from the paper's X0 = [V, 0.1 deg, -0.75 m] (or, with
    yacht_params {"start_trimmed": True}, the open-loop steady state); returns a dict of arrays
    (every record_every steps) and the final deviation."""
    h = t_end / steps
    open_loop = g_delta < 0
    # The thrust is constant (paper 002 sections 5 and 6.2): open loop, the open-loop steady
    # resistance at the speed (thrust_mode 1); closed loop, the resistance at the target's trim and
    # height (thrust_mode 2), the "desired cruising speed" of section 6.2.
    thrust = {"thrust_mode": 1} if open_loop else {"thrust_mode": 2, "cruise_theta": target[1], "cruise_z_e": target[3]}
    params = {"speed_start": speed_kn * KNOT, "start_trimmed": False, "theta_start": 0.1 * DEG, "z_e_start": -0.75, **thrust,
              "lock_appendages": open_loop, "in_plane": target[2] == 0.0, **(sea or {}), **(yacht_params or {})}
    yacht = Slave("flying_yacht", parameters=params)
    pid = Slave("yacht_pid", parameters={"g_delta": g_delta})
    pid.set(phi_desired=target[0], theta_desired=target[1], psi_desired=target[2], z_e_desired=target[3])
    # One call per exchange (sim.Slave.reals), in either standard.
    measured, pid_in = yacht.reals(MEASURED), pid.reals(MEASURED)
    pid_forces, yacht_forces, outputs = pid.reals(FORCES), yacht.reals(FORCES), yacht.reals(OUTPUTS)
    rows, forces = [], []
    t = 0.0
    t_master = t_pid = t_yacht = 0.0
    try:
        for k in range(steps + 1):
            c0 = time.perf_counter()
            m = measured.get()
            pid_in.set(m)
            f = pid_forces.get()
            yacht_forces.set(f)
            c1 = time.perf_counter()
            if k % record_every == 0 or k == steps:
                rows.append([t, *outputs.get()])
                forces.append(f)
            if k == steps:
                break
            c2 = time.perf_counter()
            pid.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            c3 = time.perf_counter()
            yacht.fmu.doStep(currentCommunicationPoint=t, communicationStepSize=h)
            c4 = time.perf_counter()
            t = (k + 1) * h
            t_master += (c1 - c0) + (c2 - c1)
            t_pid += c3 - c2
            t_yacht += c4 - c3
        steps_internal = yacht.get("internal_steps")
    finally:
        yacht.close()
        pid.close()
    data = np.array(rows)
    out = {"t": data[:, 0]}
    for i, n in enumerate(OUTPUTS):
        out[n] = data[:, i + 1]
    fa = np.array(forces)
    for i, n in enumerate(FORCES):
        out[n] = fa[:, i]
    final = [out["phi"][-1], out["theta"][-1], out["psi"][-1], out["z_e"][-1]]
    out["deviation"] = deviation(final, target)
    out["internal_steps"] = steps_internal
    if timing is not None:
        timing.update(master=t_master, pid=t_pid, yacht=t_yacht)
    return out
