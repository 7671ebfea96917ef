"""Generate the C code of a HybridModel: flows, indicators, guards, resets, outputs.

sympy's C99 printer writes every function after common-subexpression
elimination (:func:`sympy.cse`).  The value-reference table comes from
:func:`gaitlab.fmi.variables.fmu_variables`, the same list the
modelDescription.xml is written from.  Output: ``gl_model.h`` (sizes) and
``gl_model.c`` (functions and tables), the model-specific part of every FMU and
of the ``gl_simulate`` C API.
"""
from __future__ import annotations

import hashlib
import math
import re
from pathlib import Path
from collections.abc import Sequence

import sympy as sp
from sympy.printing.c import C99CodePrinter

from ..core.hybrid import HybridModel
from .variables import c_name, closed_range, fmu_variables, model_identifier

_PRINTER = C99CodePrinter()
C_DIR = Path(__file__).parent / "c"

#: the C layer's log categories (the modelDescription's LogCategories); the C
#: code gets their names from the generated gl_model.h
LOG_CATEGORIES = {
    "logEvents": "every event (impact, lift-off, fall) with its time",
    "logStatusError": "errors: bad arguments, calls in the wrong state, values out of range, impossible starts",
    "logStatusWarning": "warnings: a reset that left an active event indicator <= 0",
    "logStatusDiscard": "calls whose result is discarded",
}

#: names of the C arrays and arguments of the generated functions; a model
#: symbol may not be called so (the generated code declares a local per symbol)
_C_ARGUMENTS = {"t", "x_", "d_", "p_", "f_", "mass_", "z_", "g_", "y_", "xn_", "dn_", "ev_", "mode_"}
_C_RESERVED = {"auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else", "enum",
               "extern", "float", "for", "goto", "if", "inline", "int", "long", "register", "restrict", "return",
               "short", "signed", "sizeof", "static", "struct", "switch", "typedef", "union", "unsigned", "void",
               "volatile", "while", "_Bool", "_Complex", "_Imaginary"}
_TEMP = "cse_"  # prefix of the common subexpressions


def _symbol_names(model: HybridModel) -> dict[sp.Symbol, tuple[str, str]]:
    """Model symbol -> (C local name, array access) for every x, d and p."""
    out = {}
    for arr, syms in (("x_", model.x), ("d_", model.d), ("p_", model.p)):
        for i, s in enumerate(syms):
            name = c_name(s.name)
            if name in _C_ARGUMENTS or name in _C_RESERVED or name.startswith(_TEMP) or name[:1].isdigit():
                raise ValueError(f"model {model.name}: symbol {s.name!r} cannot be a C local name (reserved: C keywords, "
                                 f"{sorted(_C_ARGUMENTS)}, names starting with {_TEMP!r} or a digit)")
            out[s] = (name, f"{arr}[{i}]")
    names = [n for n, _ in out.values()]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"model {model.name}: symbols {dup} have the same C name")
    return out


def _c(expr) -> str:
    return _PRINTER.doprint(sp.sympify(expr))


def _block(model: HybridModel, targets: Sequence[str], exprs: Sequence[sp.Expr], indent: str = "    ") -> str:
    """C statements ``target_k = expr_k;`` sharing common subexpressions, after
    one named local per model symbol they use (``const double theta = x_[2];``)."""
    if not exprs:
        return ""
    names = _symbol_names(model)
    subs = {s: sp.Symbol(n, real=True) for s, (n, _) in names.items()}
    exprs = [sp.sympify(e) for e in exprs]
    used = set().union(*(e.free_symbols for e in exprs))
    exprs = [e.xreplace(subs) for e in exprs]
    temps, reduced = sp.cse(exprs, symbols=sp.numbered_symbols(_TEMP), optimizations="basic")
    locals_ = [f"{names[s][0]} = {names[s][1]}" for s in names if s in used]
    lines = [f"{indent}const double {', '.join(locals_)};"] if locals_ else []
    lines += [f"{indent}const double {_c(s)} = {_c(v)};" for s, v in temps]
    lines += [f"{indent}{tgt} = {_c(e)};" for tgt, e in zip(targets, reduced)]
    return "\n".join(lines) + "\n"


def _unused(*names: str) -> str:
    return "".join(f"    (void){n};\n" for n in names)


def _num(v: float | None) -> str:
    if v is None or (isinstance(v, float) and math.isinf(v)):
        return "0.0"
    return repr(float(v))


def _c_string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def external_names() -> list[str]:
    """Every external name of the shared C layer that is not the FMI API: the
    functions and tables its headers declare.  The generated gl_model.h
    prefixes each with the model identifier, so that the internals of two
    source FMUs (or of two FMUs loaded with RTLD_GLOBAL) never meet.  The
    gl_simulate C API (gl_simulate.h) keeps its names: it is a library's API."""
    names = set()
    for header in sorted(C_DIR.glob("*.h")):
        if header.name == "gl_simulate.h":
            continue
        text = re.sub(r"/\*.*?\*/", "", header.read_text(), flags=re.S)
        for line in text.splitlines():
            if line[:1].isspace() or line.startswith(("#", "typedef", "}")):
                continue  # declarations start at the left margin; members, macros and types do not count
            m = re.search(r"\b(gl_\w+)\s*(\(|\[|;)", line)
            if m:
                names.add(m.group(1))
    return sorted(names)


def model_guid(model: HybridModel) -> str:
    """A GUID/instantiation token derived from the model's symbolic definition."""
    text = repr((model.name, [str(f.rhs) for f in model.flows.values()],
                 [(e.name, str(e.indicator), str(e.reset)) for e in model.events],
                 [(q.name, q.default, q.min, q.max) for q in model.parameters]))
    h = hashlib.sha1(text.encode()).hexdigest()
    return f"{{{h[:8]}-{h[8:12]}-{h[12:16]}-{h[16:20]}-{h[20:32]}}}"


def generate_header(model: HybridModel) -> str:
    nx, nd, np_, no, ne = (len(model.states), len(model.discretes), len(model.parameters),
                           len(model.outputs), len(model.events))
    n_vars = len(fmu_variables(model))
    ident = model_identifier(model)
    lines = [f"/* generated by gaitlab.fmi.codegen from the HybridModel {model.name!r}; do not edit */",
             "#ifndef GL_MODEL_H", "#define GL_MODEL_H",
             f'#define GL_MODEL_NAME "{model.name}"',
             f'#define GL_GUID "{model_guid(model)}"']
    for key, n in (("NX", nx), ("ND", nd), ("NP", np_), ("NOUT", no), ("NEV", ne)):
        lines += [f"#define GL_{key} {n}", f"#define GL_{key}1 {max(n, 1)}"]
    lines += [f"#define GL_NMODES {len(model.modes)}", f"#define GL_NVARS {n_vars}",
              f"#define GL_DEFAULT_TOLERANCE {model.default_tolerance!r}",
              f"#define GL_MAX_STEP {float(getattr(model, 'max_step', 0.0) or 0.0)!r}",
              f"#define GL_N_LOG_CATEGORIES {len(LOG_CATEGORIES)}",
              "#define GL_LOG_CATEGORIES " + ", ".join(_c_string(c) for c in LOG_CATEGORIES),
              "/* the internals carry the model identifier: two FMUs' C layers never clash when linked together */"]
    lines += [f"#define {n} {ident}_{n}" for n in external_names()]
    lines += ['#include "gl_model_api.h"', "#endif", ""]
    return "\n".join(lines)


def _tables(model: HybridModel) -> str:
    mode_keys = sorted(model.modes)
    mode_index = {m: i for i, m in enumerate(mode_keys)}
    out = []
    rows = []
    for v in fmu_variables(model):
        rows.append(f'    {{"{v.name}", GL_{v.type.upper()}, GL_{v.kind}, {v.index}}}, /* vr {v.vr} */')
    out.append("const gl_var_info gl_vars[GL_NVARS] = {\n" + "\n".join(rows) + "\n};\n")
    rows = []
    for q in model.parameters:
        lo, hi = closed_range(q)
        rows.append(f'    {{"{q.name}", {_c_string(q.range_text())}, {_num(q.default)}, {_num(lo)}, {_num(hi)}, '
                    f'{int(lo is not None)}, {int(hi is not None)}}},')
    out.append("const gl_param_info gl_params[GL_NP1] = {\n" + ("\n".join(rows) or '    {"", "", 0, 0, 0, 0, 0}')
               + "\n};\n")
    out.append("const double gl_x_start[GL_NX1] = {" + ", ".join(_num(s.start) for s in model.states) + "};\n")
    out.append("const double gl_d_start[GL_ND1] = {" + (", ".join(_num(s.start) for s in model.discretes) or "0.0") + "};\n")
    out.append("const unsigned char gl_d_at_start_time[GL_ND1] = {"
               + (", ".join(str(int(s.at_start_time)) for s in model.discretes) or "0") + "};\n")
    out.append("const int gl_mode_values[GL_NMODES] = {" + ", ".join(str(m) for m in mode_keys) + "};\n")
    out.append(f"const int gl_start_mode = {mode_index[model.start_mode]};\n")
    active = ["{" + (", ".join(str(int(ev.active_in(m))) for ev in model.events) or "0") + "}" for m in mode_keys]
    out.append("const unsigned char gl_event_active[GL_NMODES][GL_NEV1] = {" + ", ".join(active) + "};\n")
    nxt = [str(-1 if ev.next_mode is None else mode_index[ev.next_mode]) for ev in model.events]
    out.append("const int gl_event_next_mode[GL_NEV1] = {" + (", ".join(nxt) or "-1") + "};\n")
    out.append("const unsigned char gl_event_terminal[GL_NEV1] = {"
               + (", ".join(str(int(ev.terminal)) for ev in model.events) or "0") + "};\n")
    out.append("const char *const gl_event_names[GL_NEV1] = {"
               + (", ".join(f'"{ev.name}"' for ev in model.events) or '""') + "};\n")
    return "\n".join(out)


_INPUTS = "double t, const double *x_, const double *d_, const double *p_"


def _flow_function(model: HybridModel) -> str:
    nx = len(model.states)
    mode_keys = sorted(model.modes)
    body = [f"int gl_flow(int mode_, {_INPUTS}, double *f_, double *mass_)\n{{\n",
            _unused("t", "x_", "d_", "p_", "f_", "mass_"), "    switch (mode_) {\n"]
    for i, m in enumerate(mode_keys):
        flow = model.flows[m]
        targets = [f"f_[{k}]" for k in range(nx)]
        exprs = list(flow.rhs)
        if flow.mass is not None:
            targets += [f"mass_[{r * nx + c}]" for r in range(nx) for c in range(nx)]
            exprs += [flow.mass[r, c] for r in range(nx) for c in range(nx)]
        body.append(f"    case {i}: {{ /* mode {m}: {model.modes[m]} */\n")
        body.append(_block(model, targets, exprs, indent="        "))
        body.append(f"        return {int(flow.mass is not None)};\n    }}\n")
    body.append("    default:\n        return -1;\n    }\n}\n")
    return "".join(body)


def _vector_function(model: HybridModel, name: str, out: str, exprs: Sequence[sp.Expr]) -> str:
    targets = [f"{out}[{k}]" for k in range(len(exprs))]
    return (f"void {name}({_INPUTS}, double *{out})\n{{\n"
            + _unused("t", "x_", "d_", "p_", out) + _block(model, targets, exprs) + "}\n")


def _reset_function(model: HybridModel) -> str:
    body = [f"void gl_reset(int ev_, {_INPUTS}, double *xn_, double *dn_)\n{{\n",
            _unused("t", "x_", "d_", "p_", "xn_", "dn_"), "    switch (ev_) {\n"]
    for i, ev in enumerate(model.events):
        targets = [f"xn_[{k}]" for k in range(len(model.x))] + [f"dn_[{k}]" for k in range(len(model.d))]
        exprs = [ev.reset.get(s, s) for s in model.x] + [ev.reset.get(s, s) for s in model.d]
        body.append(f"    case {i}: {{ /* {ev.name} */\n" + _block(model, targets, exprs, indent="        ")
                    + "        break;\n    }\n")
    body.append("    default:\n        break;\n    }\n}\n")
    return "".join(body)


def generate_source(model: HybridModel) -> str:
    parts = [f"/* generated by gaitlab.fmi.codegen from the HybridModel {model.name!r}; do not edit.\n"
             f" * {model.description} */\n",
             "#include \"gl_math.h\"\n#include \"gl_model.h\"\n\n",
             _tables(model), "\n", _flow_function(model), "\n",
             _vector_function(model, "gl_indicators", "z_", [ev.indicator for ev in model.events]), "\n",
             _vector_function(model, "gl_guards", "g_",
                              [sp.S.One if ev.guard is None else ev.guard for ev in model.events]), "\n",
             _reset_function(model), "\n",
             _vector_function(model, "gl_outputs", "y_", [o.expr for o in model.outputs])]
    return "".join(parts)


# --- derivatives for the variational equations (the C API's Jacobians, not the FMUs) -------------

def _smooth_diff(expr: sp.Expr, var: sp.Symbol) -> sp.Expr:
    """d expr / d var with the kinks of Max, Min and Abs as Piecewise branches (C has no Heaviside).

    An event is located where one branch is strictly active, so the branch's derivative is the
    one that applies there; at the kink itself either side is taken (measure zero)."""
    expr = sp.sympify(expr).replace(lambda e: isinstance(e, (sp.Max, sp.Min, sp.Abs)),
                                    lambda e: e.rewrite(sp.Piecewise))
    d = sp.diff(expr, var)
    return d.replace(lambda e: isinstance(e, sp.Heaviside), lambda e: sp.Piecewise((1, e.args[0] > 0), (0, True)))\
            .replace(lambda e: isinstance(e, sp.sign), lambda e: sp.Piecewise((1, e.args[0] > 0), (-1, e.args[0] < 0),
                                                                               (0, True)))


def _jac_inputs(model: HybridModel) -> list[sp.Symbol]:
    """The variables the Jacobians differentiate by: x, then d, then t."""
    from ..core.hybrid import t as time
    return [*model.x, *model.d, time]


#: functions whose kinks or jumps make a flow non-smooth
_NON_SMOOTH = (sp.Piecewise, sp.Max, sp.Min, sp.Abs, sp.Heaviside, sp.sign, sp.floor, sp.ceiling)


def smooth_flow(model: HybridModel, mode: int) -> bool:
    """Whether the flow of ``mode`` is smooth in (t, x, d).  A flow with a Piecewise (or Min, Max,
    Abs...) switches inside the mode without an event, e.g. the hopper's swing reference ends at
    t - t_phase = T_phase: its variational equations would need a saltation there that no event
    marks, so the C API refuses the Jacobian in such a mode (gl_flow_jac returns -2)."""
    flow = model.flows[mode]
    exprs = list(flow.rhs) + (list(flow.mass) if flow.mass is not None else [])
    return not any(sp.sympify(e).has(*_NON_SMOOTH) for e in exprs)


def _flow_jacobian_function(model: HybridModel) -> str:
    """gl_flow_jac: J = d(rhs)/d(x, d) - sum_k d(mass[:, k])/d(x, d) f_k (row-major nx x (nx + nd)),
    i.e. mass * d(f)/d(x, d) for f = mass^-1 rhs at the given f; writes the mass too.  Returns
    whether there is a mass matrix (0, 1), -1 for a bad mode, -2 for a non-smooth flow."""
    nx = len(model.states)
    zs = _jac_inputs(model)[:-1]
    fsym = [sp.Symbol(f"glf{k}_", real=True) for k in range(nx)]
    body = [f"int gl_flow_jac(int mode_, {_INPUTS}, const double *f_, double *jac_, double *mass_)\n{{\n",
            _unused("t", "x_", "d_", "p_", "f_", "jac_", "mass_"), "    switch (mode_) {\n"]
    for i, m in enumerate(sorted(model.modes)):
        flow = model.flows[m]
        if not smooth_flow(model, m):
            body.append(f"    case {i}: /* mode {m}: {model.modes[m]}: not smooth (see codegen.smooth_flow) */\n"
                        "        return -2;\n")
            continue
        exprs, targets = [], []
        for r in range(nx):
            for c, z in enumerate(zs):
                e = _smooth_diff(flow.rhs[r], z)
                if flow.mass is not None:
                    e -= sum(_smooth_diff(flow.mass[r, k], z) * fsym[k] for k in range(nx))
                targets.append(f"jac_[{r * len(zs) + c}]")
                exprs.append(e)
        if flow.mass is not None:
            targets += [f"mass_[{r * nx + c}]" for r in range(nx) for c in range(nx)]
            exprs += [flow.mass[r, c] for r in range(nx) for c in range(nx)]
        block = _block(model, targets, exprs, indent="        ")
        # the flow's f enters as f_[k]: one local per component it uses
        fl = [f"{s.name} = f_[{k}]" for k, s in enumerate(fsym) if any(s.name in line for line in block.splitlines())]
        body.append(f"    case {i}: {{ /* mode {m}: {model.modes[m]} */\n")
        if fl:
            body.append(f"        const double {', '.join(fl)};\n")
        body.append(block + f"        return {int(flow.mass is not None)};\n    }}\n")
    body.append("    default:\n        return -1;\n    }\n}\n")
    return "".join(body)


def _event_jacobian_functions(model: HybridModel) -> str:
    """gl_indicator_grad (d z_ev / d(x, d, t)) and gl_reset_jac (d(x+, d+) / d(x, d, t), row-major)."""
    zs = _jac_inputs(model)
    grad = [f"void gl_indicator_grad(int ev_, {_INPUTS}, double *g_)\n{{\n",
            _unused("t", "x_", "d_", "p_", "g_"), "    switch (ev_) {\n"]
    rjac = [f"void gl_reset_jac(int ev_, {_INPUTS}, double *jac_)\n{{\n",
            _unused("t", "x_", "d_", "p_", "jac_"), "    switch (ev_) {\n"]
    for i, ev in enumerate(model.events):
        g = [_smooth_diff(ev.indicator, z) for z in zs]
        grad.append(f"    case {i}: {{ /* {ev.name} */\n"
                    + _block(model, [f"g_[{c}]" for c in range(len(zs))], g, indent="        ") + "        break;\n    }\n")
        post = [ev.reset.get(s, s) for s in (*model.x, *model.d)]
        exprs = [_smooth_diff(e, z) for e in post for z in zs]
        rjac.append(f"    case {i}: {{ /* {ev.name} */\n"
                    + _block(model, [f"jac_[{k}]" for k in range(len(exprs))], exprs, indent="        ")
                    + "        break;\n    }\n")
    tail = "    default:\n        break;\n    }\n}\n"
    return "".join(grad) + tail + "\n" + "".join(rjac) + tail


def generate_jacobian_source(model: HybridModel) -> str:
    """``gl_jacobian.c``: the derivatives the variational equations and the saltation matrices need,
    differentiated symbolically from the same HybridModel as gl_model.c (see gl_jacobian.h).
    Compiled into the C API library only: the FMUs do not need them."""
    return (f"/* generated by gaitlab.fmi.codegen from the HybridModel {model.name!r}; do not edit. */\n"
            "#include \"gl_math.h\"\n#include \"gl_model.h\"\n#include \"gl_jacobian.h\"\n\n"
            + _flow_jacobian_function(model) + "\n" + _event_jacobian_functions(model))
