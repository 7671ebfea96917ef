"""gaitlab's models: the one place a model is named.

Everything that iterates over models (config loading, the FMU registry, the
report's paper list, the Snakefile) iterates over :data:`REGISTRY`.  A model is
one package ``gaitlab.<name>`` with

* ``model.py`` defining ``build_model()`` (its :class:`HybridModel`) and
  ``fmu_scenario()`` (the FMU cross-check start);
* package data ``parameters.yaml`` (every parameter declared once:
  :mod:`gaitlab.core.params`) and ``config.schema.yaml`` (the structure of its
  config; entries that mirror a parameter say so with ``x-parameter``);

and, in the checkout, ``config/<name>.yaml``, ``claims/<name>.yaml``, its
notebooks ``notebooks/<stem>.py`` and its rules ``workflow/rules/<name>.smk``.
See CONTRIBUTING.md.
"""
from __future__ import annotations

from dataclasses import dataclass
from importlib import import_module, resources
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # sympy (~1 s) is imported only when a model or its declarations are used:
    from .core import params  # the Snakefile names models and checks configs without it
    from .core.hybrid import HybridModel

PARAMETERS_FILE = "parameters.yaml"


@dataclass(frozen=True)
class ModelSpec:
    """Where a model's pieces live; every path and name derives from ``name``."""

    name: str  #: registry key = config top-level key = results/figures folder = claims file stem
    title: str  #: the paper, one line (for --help and listings)
    notebooks: tuple[str, ...] = ()  #: stems of notebooks/<stem>.py, in reading order
    package: str = ""  #: the model's Python package; default ``gaitlab.<name>``
    gait: str = ""  #: "module:function" finding its gait at parameter overrides (``gaitlab gait``)

    def __post_init__(self) -> None:
        if not self.name.isidentifier() or self.name != self.name.lower():
            raise ValueError(f"model name {self.name!r} must be a lower-case Python identifier")
        if not self.package:
            object.__setattr__(self, "package", f"gaitlab.{self.name}")

    @property
    def fmu_identifier(self) -> str:
        """The FMU's modelIdentifier and file stem: the name, capitalized ("rod" -> "Rod")."""
        return self.name[:1].upper() + self.name[1:]

    # package data (present in an installed wheel)
    def data_file(self, filename: str):
        return resources.files(self.package).joinpath(filename)

    @property
    def parameters_file(self):
        return self.data_file(PARAMETERS_FILE)

    @property
    def schema_source_file(self):
        return self.data_file("config.schema.yaml")

    def declarations(self) -> tuple[params.Declaration, ...]:
        from .core import params

        return params.declarations(self.package)

    def parameter_defaults(self) -> dict[str, float]:
        from .core import params

        return params.defaults(self.package)

    def data(self) -> dict:
        """The model's package data besides its parameters (``data:`` of parameters.yaml)."""
        from .core import params

        return params.data(self.package)

    def parameter_values(self, names, **overrides) -> tuple[float, ...]:
        """Default values ordered as ``names``, with range-checked overrides."""
        from .core import params

        return params.vector(self.package, names, **overrides)

    # checkout files (the pipeline's inputs), relative to the repository root
    def config_file(self, root: str | Path = ".") -> Path:
        return Path(root) / "config" / f"{self.name}.yaml"

    def schema_file(self, root: str | Path = ".") -> Path:
        """The generated, expanded schema (written by ``gaitlab schema --write``)."""
        return Path(root) / "workflow" / "schemas" / f"{self.name}.schema.yaml"

    def claims_file(self, root: str | Path = ".") -> Path:
        return Path(root) / "claims" / f"{self.name}.yaml"

    def notebook_files(self, root: str | Path = ".") -> list[Path]:
        return [Path(root) / "notebooks" / f"{stem}.py" for stem in self.notebooks]

    def rules_file(self, root: str | Path = ".") -> Path:
        return Path(root) / "workflow" / "rules" / f"{self.name}.smk"

    def results_dir(self, root: str | Path = ".") -> Path:
        return Path(root) / "results" / self.name

    # code
    def module(self, sub: str = "model"):
        return import_module(f"{self.package}.{sub}")

    def build(self) -> HybridModel:
        return self.module().build_model()

    def fmu_scenario(self) -> dict:
        return self.module().fmu_scenario()

    def find_gait(self, overrides: dict[str, float] | None = None):
        """The model's gait (a :class:`gaitlab.gaits.Gait`) at its defaults with ``overrides``."""
        if not self.gait:
            raise NotImplementedError(f"model {self.name!r} declares no gait finder")
        module, func = self.gait.split(":")
        return getattr(import_module(module), func)(dict(overrides or {}))


#: name -> ModelSpec, in the order the report and listings show them
REGISTRY: dict[str, ModelSpec] = {spec.name: spec for spec in (
    ModelSpec("rod", "Miyamoto et al., A Study of Bouncing Rod Dynamics Aiming at Passive Running", ("rod",),
              gait="gaitlab.gaits:rod"),
    ModelSpec("biped", "Anstensrud, 2-D Passive Compass Biped Walker (NTNU MSc thesis 2013)",
              ("biped_1_model", "biped_2_gaits", "biped_3_stability"), gait="gaitlab.gaits:biped"),
    ModelSpec("hopper", "Lee & Oh, Hopping system control with an approximated dynamics model and upper-body "
              "motion (JMST 2015)", ("hopper",), gait="gaitlab.gaits:hopper"),
)}


def register(model: ModelSpec) -> ModelSpec:
    """Add a model from outside gaitlab's tree (a plugin package, or a test's temporary one)."""
    if model.name in REGISTRY and REGISTRY[model.name] != model:
        raise ValueError(f"model {model.name!r} is already registered as {REGISTRY[model.name]}")
    REGISTRY[model.name] = model
    return model


def names() -> list[str]:
    return list(REGISTRY)


def spec(name: str) -> ModelSpec:
    """The ModelSpec called ``name``; an unknown name lists the known ones."""
    try:
        return REGISTRY[name]
    except KeyError:
        raise KeyError(f"unknown model {name!r}; known models: {', '.join(REGISTRY)}") from None


def get_model(name: str) -> HybridModel:
    """The HybridModel called ``name``; unknown names list the known ones."""
    return spec(name).build()
