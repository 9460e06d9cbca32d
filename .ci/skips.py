"""Count the skipped tests of a pytest JUnit XML report by reason, on one line.

``python3 .ci/skips.py REPORT.xml`` is what ``.ci/run`` prints last: a skip is allowed only
for a missing optional package, and the line shows at a glance whether any other reason
crept in. Expected failures (``xfail``) are not skips and are left out.
"""

from __future__ import annotations

import sys
import xml.etree.ElementTree as ElementTree
from collections import Counter
from pathlib import Path


def skip_reasons(report: Path) -> Counter[str]:
    """Skipped test cases of the JUnit XML file ``report``, counted by skip reason."""
    reasons: Counter[str] = Counter()
    for case in ElementTree.parse(report).getroot().iter("testcase"):
        for skipped in case.iter("skipped"):
            if skipped.get("type") != "pytest.xfail":
                reasons[skipped.get("message") or "no reason given"] += 1
    return reasons


def summary(report: Path) -> str:
    """``skipped: N (n1 reason one; n2 reason two)``, the commonest reason first."""
    if not report.is_file():
        return f"skipped: unknown (no test report at {report})"
    reasons = skip_reasons(report)
    if not reasons:
        return "skipped: 0"
    parts = "; ".join(f"{count} {reason}" for reason, count in
                      sorted(reasons.items(), key=lambda item: (-item[1], item[0])))
    return f"skipped: {sum(reasons.values())} ({parts})"


if __name__ == "__main__":
    print(summary(Path(sys.argv[1])))
