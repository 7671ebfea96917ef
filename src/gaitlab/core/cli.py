"""The shared shape of every model's command line (``python -m gaitlab.<model> <target> ...``)."""
from __future__ import annotations

import argparse
import sys

from .config import ConfigError, load


def model_parser(model: str, doc: str | None, targets: tuple[str, ...]) -> argparse.ArgumentParser:
    """A parser with the arguments every model's pipeline step takes."""
    ap = argparse.ArgumentParser(prog=f"python -m gaitlab.{model}", description=doc,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("target", help=f"one of {', '.join(targets)}")
    ap.add_argument("--config", required=True, help=f"config/{model}.yaml")
    ap.add_argument("--schema", required=True, help=f"workflow/schemas/{model}.schema.yaml")
    ap.add_argument("--out", required=True, help="output path prefix (suffixes are added)")
    return ap


def parse(ap: argparse.ArgumentParser, model: str, targets: tuple[str, ...], argv=None):
    """Parse, reject an unknown target, load and validate the config.

    Exits with status 2 and a message naming the bad target or config value.
    """
    args = ap.parse_args(argv)
    if args.target not in targets:
        ap.error(f"unknown target {args.target!r}; valid targets: {', '.join(targets)}")
    try:
        cfg = load(args.config, args.schema, model)
    except ConfigError as exc:
        print(exc, file=sys.stderr)
        raise SystemExit(2) from None
    return args, cfg
