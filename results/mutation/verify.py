"""verify.sh in one process: run one test file against many mutants of the last mutmut run,
importing numpy, the package and the tests once rather than once per mutant.

    python results/mutation/verify.py tests/test_travel_mutants.py NAME [NAME ...]

NAME as `mutmut results` prints it; "" runs the unmutated code, which must pass. The file is
copied into mutants/ and run there; mutmut's trampolines read MUTANT_UNDER_TEST at every call,
so setting it between runs switches the mutant. Only for test files that cache nothing across
tests (no module-level results, no functools.cache of the code under test); verify.sh has no
such limit. Prints the lines verify.sh prints.
"""

from __future__ import annotations

import io
import os
import shutil
import sys
from contextlib import redirect_stderr, redirect_stdout
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    file, names = sys.argv[1], sys.argv[2:]
    shutil.copy(ROOT / file, ROOT / "mutants" / file)
    os.chdir(ROOT / "mutants")
    sys.path.insert(0, str(ROOT / "mutants"))
    os.nice(19)
    import pytest

    for name in names:
        os.environ["MUTANT_UNDER_TEST"] = name
        out = io.StringIO()
        with redirect_stdout(out), redirect_stderr(out):
            code = pytest.main(["-q", "-x", "-p", "no:cacheprovider", "-p", "no:randomly",
                                file])
        if code == 0:
            print(f"survived {name}", flush=True)
        else:
            failed = next((line.split()[1] for line in out.getvalue().splitlines()
                           if line.startswith("FAILED ")), f"exit {int(code)}")
            print(f"killed   {name}  FAILED {failed}", flush=True)


if __name__ == "__main__":
    main()
