"""Write the canonical model as an MPS or LP file that any outside MILP solver can read.

The file holds the objective in its own units and sense: the fuel objectives are written as
maximisation (``OBJSENSE MAX``), the time objectives as minimisation, so the optimum an
outside solver reports is the objective value itself. Rows and columns carry the model's
names (``x_<receiver>_<tanker>_<side><pass>`` for the pair binaries).
"""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

from aar_opt.model.milp import MilpModel

FORMATS = ("mps", "lp")


def write_milp(model: MilpModel, path: str | Path, file_format: str) -> Path:
    """Write ``model`` to ``path`` as ``file_format`` ("mps" or "lp"); returns the path."""
    from aar_opt.solvers.highs import new_highs, pass_model

    if file_format not in FORMATS:
        raise ValueError(f"format {file_format!r} must be one of {', '.join(FORMATS)}")
    path = Path(path)
    h = new_highs()
    pass_model(h, model, own_sense=True)
    for j, name in enumerate(model.col_names):
        h.passColName(j, name)
    for i, name in enumerate(model.row_names):
        h.passRowName(i, name)
    # HiGHS picks the format from the file extension: write with the right one, then move
    with tempfile.TemporaryDirectory() as folder:
        scratch = Path(folder) / f"model.{file_format}"
        h.writeModel(str(scratch))
        if not scratch.exists():
            raise OSError(f"HiGHS did not write {file_format} file for {path}")
        shutil.move(str(scratch), path)
    return path
