"""The validator's own computation of what it checks, from SPEC §2–4 and the instance alone.

:mod:`~aar_opt.checks.racetrack` gives the pass times and the gate of every queue,
:mod:`~aar_opt.checks.paths` the curvature-bounded path lengths, and
:mod:`~aar_opt.checks.flight` each receiver's route, arrival window, hold, fuel and place in
the refuelling sequence. None of it imports the stages that build the solvers' allowed pairs
(:mod:`aar_opt.slots`, :mod:`aar_opt.travel`, :mod:`aar_opt.geometry`): a fault there cannot
hide from the validator by being repeated in it.
"""
