"""The one command-line shape of every model: ``python -m gaitlab.<model> <verb> [options]``.

Each model's ``__main__`` only declares its verbs (what each one computes, which
files it reads and which it writes) and hands them to :func:`main`.  Every path
is named by an option of its own (``--json``, ``--png`` ...), so a Snakemake
rule passes its ``{input}`` and ``{output}`` paths through unchanged and never
retypes one.  A bad config value stops the verb before any work: one line on
stderr, exit status 2.
"""
from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from dataclasses import dataclass

from .config import ConfigError, load


@dataclass(frozen=True)
class Verb:
    """One sub-command: ``run(args, cfg)`` with ``cfg`` the validated config section (or None)."""

    run: Callable[[argparse.Namespace, dict | None], object]
    help: str
    inputs: tuple[str, ...] = ()  # required options naming files it reads
    outputs: tuple[str, ...] = ()  # required options naming files it writes
    options: tuple[tuple[str, dict], ...] = ()  # other arguments: (flag, argparse keywords)
    config: bool = True  # takes --config and --schema


def _option(name: str) -> str:
    return "--" + name.replace("_", "-")


def parser(model: str, doc: str | None, verbs: dict[str, Verb]) -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog=f"python -m gaitlab.{model}", description=doc,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="verb", required=True, metavar="verb",
                            help=f"one of {', '.join(verbs)}")
    for name, verb in verbs.items():
        sp = sub.add_parser(name, help=verb.help, description=verb.help)
        if verb.config:
            sp.add_argument("--config", required=True, metavar="PATH",
                            help=f"the {model} config (config/{model}.yaml, or the pipeline's merged copy)")
            sp.add_argument("--schema", required=True, metavar="PATH", help=f"workflow/schemas/{model}.schema.yaml")
        for key in verb.inputs:
            sp.add_argument(_option(key), dest=key, required=True, metavar="PATH", help="input file")
        for key in verb.outputs:
            sp.add_argument(_option(key), dest=key, required=True, metavar="PATH", help="output file (written atomically)")
        for flag, kw in verb.options:
            sp.add_argument(flag, **kw)
    return ap


def main(model: str, doc: str | None, verbs: dict[str, Verb], argv=None) -> int:
    """Parse ``argv``, validate the config if the verb takes one, run the verb."""
    args = parser(model, doc, verbs).parse_args(argv)
    verb = verbs[args.verb]
    cfg = None
    if verb.config:
        try:
            cfg = load(args.config, args.schema, model)
        except (ConfigError, OSError) as exc:
            print(f"python -m gaitlab.{model} {args.verb}: {exc}", file=sys.stderr)
            return 2
    verb.run(args, cfg)
    return 0
