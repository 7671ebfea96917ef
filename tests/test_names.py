"""One name per module across the tree: every import in the project's Python files, parsed with `ast`.

A reader who meets `rod_model.f` in one file and `rm.f` in another, or `rm` meaning the rod's model
here and the biped's return map there, has to look up the import each time. The rules:
(a) no alias of one or two characters, except the universal np, sp and plt;
(b) a module (its absolute dotted name, relative imports resolved) is bound under one name everywhere;
(c) an alias names one module everywhere;
(d) a gaitlab module is bound under its own name, or as `<package>_<name>` when another gaitlab module
    has the same name (rod_model, biped_model, hopper_model), so the name alone says which one it is.
"""
from __future__ import annotations

import ast
import importlib.util
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
#: the package trees: src/ and the extra model's tests/data/extra_model/src, copied beside it by its test
SRC_ROOTS = [SRC] + sorted(p for p in (ROOT / "tests").rglob("src") if (p / "gaitlab").is_dir())
TREES = ("src", "tests", "notebooks", "benchmarks", "scripts")
SHORT_ALLOWED = {"np", "sp", "plt"}


def python_files() -> list[Path]:
    return sorted(f for tree in TREES for f in (ROOT / tree).rglob("*.py"))


def source_root(path: Path) -> Path | None:
    return next((root for root in SRC_ROOTS if path.is_relative_to(root)), None)


def package_of(path: Path) -> list[str]:
    """The dotted package a package file's relative imports start from (a package's __init__ is in itself)."""
    return list(path.relative_to(source_root(path)).with_suffix("").parts[:-1])


def is_module(dotted: str) -> bool:
    """Whether `dotted` names a module or package (not a function or constant of one)."""
    parts = dotted.split(".")
    if parts[0] == "gaitlab":
        return any(root.joinpath(*parts).with_suffix(".py").exists() or (root.joinpath(*parts) / "__init__.py").exists()
                   for root in SRC_ROOTS)
    try:
        return importlib.util.find_spec(dotted) is not None
    except (ImportError, ValueError):  # the parent is not a package, or an optional tool is absent
        return False


def imports(path: Path):
    """(line, dotted module or name, alias or None, bound name) for each name an import statement binds."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                # `import a.b` binds `a` but the code reads `a.b.x`: the dotted name is what the reader sees
                yield node.lineno, a.name, a.asname, a.asname or a.name
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                assert source_root(path), f"{path}:{node.lineno}: a relative import outside a package tree"
                package = package_of(path)
                base = package[:len(package) - (node.level - 1)] + ([node.module] if node.module else [])
                module = ".".join(base)
            else:
                module = node.module
            for a in node.names:
                yield node.lineno, f"{module}.{a.name}", a.asname, a.asname or a.name


def module_bindings() -> dict[str, dict[str, list[str]]]:
    """module -> bound name -> where (file:line), over the whole tree."""
    found: dict[str, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    for path in python_files():
        for line, dotted, _alias, bound in imports(path):
            if is_module(dotted):
                found[dotted][bound].append(f"{path.relative_to(ROOT)}:{line}")
    return found


def test_the_walk_sees_the_tree():
    """Guards the rules below against passing vacuously (a wrong root, a parse that finds nothing)."""
    found = module_bindings()
    assert len(python_files()) > 100
    assert dict(found["gaitlab.rod.model"]).keys() == {"rod_model"}
    assert "numpy" in found and "gaitlab.hopper.basin" in found


def test_no_one_or_two_letter_aliases():
    short = [f"{path.relative_to(ROOT)}:{line}: {dotted} as {alias}"
             for path in python_files() for line, dotted, alias, _ in imports(path)
             if alias is not None and len(alias) <= 2 and alias not in SHORT_ALLOWED]
    assert not short, "aliases of one or two characters (allowed: np, sp, plt):\n" + "\n".join(short)


def test_each_module_has_one_name():
    several = {module: {name: where[:3] for name, where in names.items()}
               for module, names in module_bindings().items() if len(names) > 1}
    assert not several, f"modules bound under more than one name: {several}"


def test_each_alias_names_one_module():
    aliased: dict[str, set[str]] = defaultdict(set)
    for path in python_files():
        for _line, dotted, alias, _ in imports(path):
            if alias is not None and is_module(dotted):
                aliased[alias].add(dotted)
    clashes = {alias: sorted(modules) for alias, modules in aliased.items() if len(modules) > 1}
    assert not clashes, f"one alias for several modules: {clashes}"


def test_gaitlab_module_names_say_which_module():
    stems = Counter(p.stem for root in SRC_ROOTS for p in root.rglob("*.py") if p.stem not in ("__init__", "__main__"))
    wrong = []
    for module, names in module_bindings().items():
        parts = module.split(".")
        if parts[0] != "gaitlab" or any((root.joinpath(*parts) / "__init__.py").exists() for root in SRC_ROOTS):
            continue  # packages (gaitlab.rod) keep their own name
        expected = f"{parts[-2]}_{parts[-1]}" if stems[parts[-1]] > 1 else parts[-1]
        wrong += [f"{module} as {name} (expected {expected}): {where[0]}" for name, where in names.items()
                  if name != expected]
    assert not wrong, "\n".join(wrong)
