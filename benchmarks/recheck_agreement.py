"""How often `recheck` re-verifies what `check` decided, over the hand-derived corpus.

The corpus is tests/kernel/agreement.py (every spec with its truth derived by hand): each spec
is checked and its certificate re-checked, in this process, and the counts are printed: specs,
decided by check (proved or refuted), agreeing with the hand-derived truth, re-verified,
undecided grouped by the first statement recheck did not re-derive, failed (a genuine
certificate refused: a kernel bug). About a second a spec.

    .venv/bin/python benchmarks/recheck_agreement.py [--only SUBSTRING] [--list]
"""

from __future__ import annotations

import argparse
import collections
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from tests.kernel.agreement import cases, run  # noqa: E402


def main() -> None:
    args = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    args.add_argument("--only", default="", help="only the specs whose name contains this")
    args.add_argument("--list", action="store_true", help="print every spec that is not re-verified")
    options = args.parse_args()
    chosen = [c for c in cases() if options.only in c.name]
    with tempfile.TemporaryDirectory() as scratch:
        outcomes = [run(c, Path(scratch)) for c in chosen]
    decided = [o for o in outcomes if o.decided]
    counts = collections.Counter(o.recheck for o in decided)
    print(
        f"specs {len(outcomes)}, decided by check {len(decided)}, agreeing with the truth "
        f"{sum(not o.wrong for o in outcomes)}, re-verified {counts['RE-VERIFIED']}, "
        f"undecided {counts['UNDECIDED']}, failed {counts['FAILED']}"
    )
    for o in outcomes:
        if o.wrong:
            print(f"  check disagrees  {o.case.name}: {'; '.join(o.wrong)}")
    reasons = collections.Counter(o.reason for o in decided if o.recheck == "UNDECIDED")
    for why, n in reasons.most_common():
        print(f"  undecided {n:3d}  {why}")
    for o in decided:
        if o.recheck not in ("RE-VERIFIED", "UNDECIDED"):
            print(f"  {o.recheck.lower():9s} {o.case.name}: {o.reason}")
    if options.list:
        for o in outcomes:
            if o.recheck != "RE-VERIFIED":
                print(f"  {o.case.name}: {o.verdict}, {o.recheck}: {o.reason}")


if __name__ == "__main__":
    main()
