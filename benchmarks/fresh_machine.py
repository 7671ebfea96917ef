"""Fresh-machine benchmark: prints the wall time of the README's two commands, asserts nothing.

    python benchmarks/fresh_machine.py [--with-cargo] [--ref REF] [--json FILE]
    python benchmarks/fresh_machine.py --from-json FILE     # print a run measured before

Runs ``scripts/fresh_machine_check.sh``: a fresh clone, an empty HOME (no pip,
fmi-sim or gaitlab cache) and a PATH without cargo (``--with-cargo`` keeps it,
and fmi-sim is then built by the pipeline's own job).  Slow: the first
``./run pipeline`` creates ``.venv`` from the lock and builds everything.
For scale it prints the first ``./run pipeline`` that issue 8 measured before
this change (7 min 52 s on the 2-core machine, fmi-sim's cargo build in front).
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ISSUE8_FIRST_PIPELINE_S = 7 * 60 + 52  # measured in issue 8, before: for the ratio only


def show(res: dict) -> None:
    p, t = res["pipeline"], res["test"]
    fmisim = res.get("fmi_sim") or {}
    print(f"fresh machine ({res['mode']}), gaitlab {res['commit']}:")
    print(f"  ./run pipeline  {p['seconds']:8.1f} s  (exit {p['exit']})  "
          f"{p['seconds'] / ISSUE8_FIRST_PIPELINE_S:.2f}x issue 8's first run ({ISSUE8_FIRST_PIPELINE_S} s)")
    print(f"  ./run test      {t['seconds']:8.1f} s  (exit {t['exit']})")
    print(f"  both            {p['seconds'] + t['seconds']:8.1f} s")
    print("  fmi-sim: " + (fmisim.get("version") or "") if fmisim.get("available")
          else f"  fmi-sim: not available ({fmisim.get('reason', 'no status written')})")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--with-cargo", action="store_true")
    ap.add_argument("--ref", default="HEAD")
    ap.add_argument("--json", type=Path, help="also keep the measured times here")
    ap.add_argument("--from-json", type=Path, help="print the times of an earlier run instead of measuring")
    args = ap.parse_args()
    if args.from_json:
        show(json.loads(args.from_json.read_text()))
        return 0
    with tempfile.TemporaryDirectory() as tmp:
        out = args.json or Path(tmp) / "fresh.json"
        cmd = ["bash", str(ROOT / "scripts" / "fresh_machine_check.sh"), "--ref", args.ref, "--json", str(out)]
        rc = subprocess.run(cmd + (["--with-cargo"] if args.with_cargo else []), check=False).returncode
        if not out.exists():
            print("the fresh-machine check wrote no times", file=sys.stderr)
            return 1
        show(json.loads(out.read_text()))
    return rc


if __name__ == "__main__":
    sys.exit(main())
