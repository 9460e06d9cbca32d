"""aar-opt: rendezvous scheduling for autonomous aerial refuelling of UAV fleets.

The pipeline, one module per stage: :mod:`aar_opt.instance` (data) and
:mod:`aar_opt.instance_format` (its JSON) →
:mod:`aar_opt.geometry` (racetracks, queue points) → :mod:`aar_opt.travel` (path lengths) →
:mod:`aar_opt.slots` (tanker passes, windows, allowed pairs, sequence) → :mod:`aar_opt.model`
(the canonical sparse MILP) → :mod:`aar_opt.solvers` → :mod:`aar_opt.schedule` →
:mod:`aar_opt.validate` → :mod:`aar_opt.bench` → :mod:`aar_opt.report`; :mod:`aar_opt.sim`
flies a schedule.
"""

__version__ = "0.1.0"
