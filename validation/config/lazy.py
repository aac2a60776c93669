"""A package's public names imported on first use (PEP 562 module `__getattr__`).

`import validation` and the planner packages would otherwise import everything they re-export:
pandas, scipy.optimize and scipy.integrate, CasADi's planners, which a `dragval` command mostly
does not need (scipy.integrate and scipy.optimize alone were 0.7 s of every fresh `dragval run`,
reports/benchmarks.md). `from package import name` works as before.
"""

from __future__ import annotations

import importlib
import sys


def lazy_exports(package: str, where: dict[str, tuple[str, str | None]]):
    """(`__getattr__`, `__dir__`) for `package`: `where` maps each public name to (module,
    attribute), the module absolute or relative to `package`, attribute None for the module
    itself."""

    def __getattr__(name: str):
        if name not in where:
            raise AttributeError(f"module '{package}' has no attribute '{name}'")
        module, attr = where[name]
        value = importlib.import_module(module, package)
        if attr is not None:
            value = getattr(value, attr)
        setattr(sys.modules[package], name, value)  # later lookups skip __getattr__
        return value

    def __dir__() -> list[str]:
        return sorted({*vars(sys.modules[package]), *where})

    return __getattr__, __dir__


def names_in(modules: dict[str, tuple[str, ...]]) -> dict[str, tuple[str, str]]:
    """`lazy_exports`'s map from each module's public names: {module: (name, ...)} gives
    {name: (module, name)}."""
    return {name: (module, name) for module, names in modules.items() for name in names}
