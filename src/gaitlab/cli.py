"""``gaitlab``: the command line for one-off work without Snakemake.

    gaitlab models                                   the registered models
    gaitlab params MODEL                             its declared parameters (unit, default, range, source)
    gaitlab gait MODEL [--set NAME=VALUE ...]        its gait (fixed point) and the multipliers there
    gaitlab simulate MODEL --events N --out F.csv    N events from a start, one CSV row per event
    gaitlab fmu MODEL --out F.fmu [--fmi-version 3]  build its FMU
    gaitlab validate CONFIG [--model MODEL]          check a config file; nothing is computed
    gaitlab schema [--write]                         check (or rewrite) workflow/schemas/ from package data

A value may carry a unit, converted to the declared one: ``--set M=460g``.
Bad input (an unknown model or parameter, a value out of range, a bad config)
is one line on stderr and exit status 2, before any work.
"""
from __future__ import annotations

import argparse
import csv
import io
import math
import re
import sys
import threading
from contextlib import contextmanager
from pathlib import Path

from .core import config
from .core import units as core_units
from .core.io import write_text
from .models import REGISTRY, spec

EXIT_BAD_INPUT = 2


class BadInput(ValueError):
    """A command-line value that is refused before any work."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, as every other refusal, instead of usage + message
        raise BadInput(f"{message} (see {self.prog} --help)")


# ---------------------------------------------------------------- values

_QUANTITY = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def parse_assignment(text: str, declared: dict[str, str], what: str) -> tuple[str, float]:
    """``NAME=VALUE[UNIT]`` -> (NAME, value in the declared unit); ``declared``: name -> unit."""
    name, sep, rhs = text.partition("=")
    name = name.strip()
    if not sep:
        raise BadInput(f"{what} {text!r}: expected NAME=VALUE")
    if name not in declared:
        raise BadInput(f"{what} {name!r} is unknown; known: {', '.join(declared)}")
    m = _QUANTITY.match(rhs)
    if not m:
        raise BadInput(f"{what} {name} = {rhs!r} is not a number (optionally followed by a unit)")
    value = float(m.group(1))
    if not math.isfinite(value):
        raise BadInput(f"{what} {name} = {rhs!r} is not a finite number")
    if m.group(2):
        try:
            value = core_units.convert(value, m.group(2), declared[name] or "1")
        except core_units.UnitError as exc:
            raise BadInput(f"{what} {name} = {rhs!r}: {exc}") from None
    return name, value


def parameter_overrides(model: str, sets: list[str]) -> dict[str, float]:
    decls = {d.name: d for d in spec(model).declarations()}
    out = dict(parse_assignment(s, {n: d.unit for n, d in decls.items()}, f"{model} parameter") for s in sets)
    for name, value in out.items():
        if not decls[name].contains(value):
            unit = "" if decls[name].unit in core_units.DIMENSIONLESS else f" {decls[name].unit}"
            raise BadInput(f"{model} parameter {name} = {value!r}{unit} is outside its valid range "
                           f"{decls[name].range_text()}")
    return out


# ---------------------------------------------------------------- progress

@contextmanager
def busy(desc: str):
    """An elapsed-time bar for a computation with no natural count (hidden when stderr is no terminal)."""
    from tqdm import tqdm

    bar = tqdm(desc=desc, total=None, bar_format="{desc}: {elapsed}", file=sys.stderr, disable=None)
    stop = threading.Event()

    def tick():
        while not stop.wait(0.5):
            bar.refresh()

    thread = threading.Thread(target=tick, daemon=True)
    thread.start()
    try:
        yield bar
    finally:
        stop.set()
        thread.join()
        bar.close()


# ---------------------------------------------------------------- verbs

def cmd_models(args) -> int:
    for name, s in REGISTRY.items():
        print(f"{name:8s} FMU {s.fmu_identifier:8s} {s.title}")
    return 0


def cmd_params(args) -> int:
    rows = [(d.name, repr(d.default), d.unit, d.range_text(), d.description, d.source) for d in spec(args.model).declarations()]
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    for r in rows:
        print("  ".join(c.ljust(w) for c, w in zip(r[:4], widths)) + f"  {r[4]} [{r[5]}]")
    return 0


def _complex(z: complex) -> str:
    return f"{z.real:+.6f}" if abs(z.imag) < 1e-12 else f"{z.real:+.6f}{z.imag:+.6f}j"


def cmd_gait(args) -> int:
    from .gaits import GaitNotFound

    overrides = parameter_overrides(args.model, args.set)
    try:
        with busy(f"{args.model}: searching the gait"):
            gait = spec(args.model).find_gait(overrides)
    except GaitNotFound as exc:
        print(f"gaitlab gait: {exc}", file=sys.stderr)
        return 1
    print(f"{args.model} gait, {gait.section}:")
    for k, v in gait.coordinates.items():
        print(f"  {k:8s} = {v!r}")
    for k, v in gait.info.items():
        print(f"  ({k} = {v!r})")
    print("multipliers (|lambda|):")
    for z in gait.multipliers:
        print(f"  {_complex(z):>24s}   |{abs(z):.6f}|")
    print("stable" if gait.stable else "unstable", f"(largest |lambda| = {max(abs(z) for z in gait.multipliers):.6f})")
    return 0


def _num(v) -> str:
    return repr(float(v))  # shortest round-trip text: the CSV reads back to the same doubles


def cmd_simulate(args) -> int:
    from tqdm import tqdm

    from .core.simulate import MAX_EVENTS, Simulator

    if args.events < 1:
        raise BadInput(f"--events = {args.events} is outside its valid range [1, inf)")
    if not args.max_interval > 0 or not math.isfinite(args.max_interval):
        raise BadInput(f"--max-interval = {args.max_interval} is outside its valid range (0, inf)")
    overrides = parameter_overrides(args.model, args.set)
    model = spec(args.model).build()
    starts = {s.name: s.start for s in model.states}
    starts.update(parse_assignment(s, {st.name: st.unit for st in model.states}, f"{args.model} state") for s in args.start)
    sim = Simulator(model)
    p = model.parameter_vector(overrides)
    x = [starts[s.name] for s in model.states]
    d, mode, t = None, None, 0.0
    names = [s.name for s in model.states] + [v.name for v in model.discretes]
    buf = io.StringIO()
    out = csv.writer(buf, lineterminator="\n")
    out.writerow(["event", "t", "name", "mode", *names])
    out.writerow([0, _num(t), "start", model.start_mode, *map(_num, x), *(_num(v.start) for v in model.discretes)])
    status = MAX_EVENTS
    with tqdm(total=args.events, desc=f"{args.model}: events", unit="event", file=sys.stderr, disable=None) as bar:
        for k in range(1, args.events + 1):
            tr = sim.simulate(x, p, d0=d, mode0=mode, t0=t, max_events=1, max_interval=args.max_interval)
            status = tr.status
            if status != MAX_EVENTS or not tr.events:
                break
            e = tr.events[-1]
            out.writerow([k, _num(e.t), e.name, e.mode_after, *map(_num, e.x_plus), *map(_num, e.d_plus)])
            x, d, mode, t = tr.x_final, tr.d_final, tr.mode_final, tr.t_final
            bar.update(1)
    write_text(args.out, buf.getvalue())
    n = buf.getvalue().count("\n") - 2
    print(f"{args.out}: {n} events" + ("" if status == MAX_EVENTS else f"; stopped early: {status} {tr.message}".rstrip()))
    return 0 if status == MAX_EVENTS else 1


def cmd_fmu(args) -> int:
    from .fmi.build import build_fmu

    if args.out.suffix != ".fmu":
        raise BadInput(f"--out {args.out}: an FMU file name ends in .fmu")
    model = spec(args.model).build()
    with busy(f"{args.model}: building FMI {args.fmi_version} FMU"):
        path = build_fmu(model, args.fmi_version, args.out)
    print(path)
    return 0


def _model_of(path: Path, given: str | None) -> str:
    if given:
        return spec(given).name
    try:
        import yaml

        keys = list(yaml.safe_load(path.read_text()) or {})
    except (OSError, ValueError) as exc:
        raise config.ConfigError(f"config file {path}: {exc}".splitlines()[0]) from None
    known = [k for k in keys if k in REGISTRY]
    if len(known) != 1:
        raise BadInput(f"config file {path}: top-level keys {keys} name no single model; known: {', '.join(REGISTRY)} "
                       f"(or pass --model)")
    return known[0]


def cmd_validate(args) -> int:
    name = _model_of(args.config, args.model)
    section = config.load(args.config, args.schema, name)
    print(f"{args.config}: valid {name} configuration ({len(section)} sections)")
    return 0


def cmd_schema(args) -> int:
    stale = []
    for name, s in REGISTRY.items():
        path, text = s.schema_file(args.root), config.schema_text(name)
        if args.write:
            write_text(path, text)
        elif not path.is_file() or path.read_text() != text:
            stale.append(str(path))
    if stale:
        print(f"gaitlab schema: out of date: {', '.join(stale)} (run `gaitlab schema --write`)", file=sys.stderr)
        return 1
    return 0


# ---------------------------------------------------------------- parser

def parser() -> argparse.ArgumentParser:
    models = ", ".join(REGISTRY)
    ap = _Parser(prog="gaitlab", description=__doc__ + f"\nmodels: {models}",
                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="verb", required=True, metavar="VERB", parser_class=_Parser)

    def verb(name, func, help_):
        p = sub.add_parser(name, help=help_, description=help_)
        p.set_defaults(func=func)
        return p

    def with_model(p):
        p.add_argument("model", choices=list(REGISTRY), metavar="MODEL", help=f"one of {models}")
        return p

    verb("models", cmd_models, "list the registered models")
    with_model(verb("params", cmd_params, "a model's declared parameters"))
    g = with_model(verb("gait", cmd_gait, "find a model's gait (fixed point) and print its multipliers"))
    g.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="parameter override (repeatable)")
    s = with_model(verb("simulate", cmd_simulate, "simulate N events (impacts, steps, phases) and write them as CSV"))
    s.add_argument("--events", type=int, required=True, help="number of events")
    s.add_argument("--out", type=Path, required=True, help="CSV file, one row per event (the start first)")
    s.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="parameter override (repeatable)")
    s.add_argument("--start", action="append", default=[], metavar="STATE=VALUE",
                   help="start state override (default: the model's declared start)")
    s.add_argument("--max-interval", type=float, default=10.0, help="s without an event that stops the run")
    f = with_model(verb("fmu", cmd_fmu, "build a model's FMU"))
    f.add_argument("--out", type=Path, required=True)
    f.add_argument("--fmi-version", type=int, choices=(2, 3), default=2)
    v = verb("validate", cmd_validate, "validate a config file (before any work: key, value, valid range)")
    v.add_argument("config", type=Path)
    v.add_argument("--model", choices=list(REGISTRY), help="the model (default: the file's top-level key)")
    v.add_argument("--schema", type=Path, default=None, help="schema file (default: the model's, from package data)")
    c = verb("schema", cmd_schema, "check workflow/schemas/ against the package data, or rewrite it")
    c.add_argument("--write", action="store_true")
    c.add_argument("--root", type=Path, default=Path("."), help="repository root")
    return ap


def one_line(text: str) -> str:
    """A multi-line message ("invalid configuration:" + one problem a line) as one line."""
    lines = [line.strip() for line in text.splitlines() if line.strip()]
    if len(lines) > 1 and lines[0].endswith(":"):
        return f"{lines[0]} {'; '.join(lines[1:])}"
    return "; ".join(lines)


def main(argv: list[str] | None = None) -> int:
    try:
        args = parser().parse_args(argv)
        return args.func(args)
    except (BadInput, config.ConfigError, core_units.UnitError) as exc:  # bad input; anything else is a bug: traceback
        print(f"gaitlab: error: {one_line(str(exc))}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except BrokenPipeError:  # `gaitlab params hopper | head`
        sys.stderr.close()
        return 0
    except KeyboardInterrupt:
        print("gaitlab: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
