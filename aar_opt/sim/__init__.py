"""Kinematic simulation of a schedule (SPEC §8, paper Sec. IV.C and V).

:mod:`~aar_opt.sim.machine` the receiver state table, :mod:`~aar_opt.sim.controller` queue
layout and flight plan, :mod:`~aar_opt.sim.kinematics` path segments, tanker motion and
sampling, :mod:`~aar_opt.sim.engine` the event engine, :mod:`~aar_opt.sim.replan`
re-planning after a docking failure or a missed slot, :mod:`~aar_opt.sim.separation` cruise
levels and the separation check, :mod:`~aar_opt.sim.report` the report,
:mod:`~aar_opt.sim.simulate` the entry point, :mod:`~aar_opt.sim.figures` the paper's Fig. 9
and Fig. 10.
"""

from aar_opt.sim.report import FUEL_TOL_KG, ReceiverReport, SimResult
from aar_opt.sim.simulate import (
    DEFAULT_STEP_S,
    SLOT_TOL_S,
    parse_failure,
    simulate,
    write_trajectories,
)

__all__ = ["DEFAULT_STEP_S", "FUEL_TOL_KG", "SLOT_TOL_S", "ReceiverReport", "SimResult",
           "parse_failure", "simulate", "write_trajectories"]
