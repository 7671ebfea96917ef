"""Command line of the site: build it, or photograph its landing page.

    python -m gaitlab.site build --root . --paper rod --paper biped --paper hopper --out results/site
    python -m gaitlab.site screenshot results/site/index.html results/report/site_landing.png
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..models import names

KNOWN_PAPERS = tuple(names())  # every registered model (the paper it reproduces)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gaitlab.site", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="command", required=True)
    b = sub.add_parser("build", help="build the site")
    b.add_argument("--root", default=".", help="the repository root (default: .)")
    b.add_argument("--paper", action="append", required=True, help=f"a paper key, one of {', '.join(KNOWN_PAPERS)}")
    b.add_argument("--out", required=True, help="the site's directory (replaced atomically)")
    s = sub.add_parser("screenshot", help="a PNG of a page at 1280 px width, offline")
    s.add_argument("page")
    s.add_argument("png")
    args = ap.parse_args(argv)
    if args.command == "build":
        bad = [k for k in args.paper if k not in KNOWN_PAPERS]
        if bad or len(set(args.paper)) != len(args.paper):
            ap.error(f"--paper {bad or args.paper}: each must be one of {', '.join(KNOWN_PAPERS)}, once")
        root = Path(args.root)
        if not (root / "claims").is_dir():
            ap.error(f"--root {root}: not a gaitlab checkout (no claims/ folder)")
        from .build import build
        try:
            build(root.resolve(), args.paper, Path(args.out))
        except (FileNotFoundError, ValueError, KeyError, RuntimeError) as exc:  # bad or missing input: say which
            print(f"error: {exc.args[0] if isinstance(exc, KeyError) else exc}", file=sys.stderr)
            return 1
        return 0
    page = Path(args.page)
    if not page.is_file() or page.suffix != ".html":
        ap.error(f"page {page}: must be an existing .html file")
    if Path(args.png).suffix != ".png":
        ap.error(f"png {args.png}: must end in .png")
    from .browser import screenshot
    screenshot(page, Path(args.png))
    return 0


if __name__ == "__main__":
    sys.exit(main())
