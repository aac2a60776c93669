"""The package's layers, read from its imports (issue #14): config → planners | orekit → runs →
reports, ops, view → cli. No import cycles; each layer imports only the layers below it; the
planners are pure (numpy, scipy, casadi: no matplotlib, Orekit, JPype or file writes)."""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "validation"

# what each top-level part of the package may import from the others
BELOW = {
    "config": {"config", "planners.registry"},  # the schema names the planner methods
    "planners": {"config", "planners"},
    "orekit": {"config", "orekit"},
    "runs": {"config", "planners", "orekit", "runs"},
    # ensembles and closed loops are built on replays, as the reports are
    "ensemble": {"config", "planners", "orekit", "runs", "ensemble"},
    # a closed-loop ensemble flies the ensembles' dispersions (operations.ensemble)
    "operations": {"config", "planners", "orekit", "runs", "ensemble", "operations"},
    "reports": {"config", "planners", "orekit", "runs", "ensemble", "operations", "reports"},
    "ops": {"config", "planners", "orekit", "runs", "ops", "cliargs"},
    "view": {"config", "runs", "view"},
}


def _modules() -> dict[str, Path]:
    mods = {}
    for path in PACKAGE.rglob("*.py"):
        parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        mods[".".join(parts)] = path
    return mods


MODULES = _modules()


def _imports(module: str, path: Path) -> set[str]:
    """Modules of the package `module` imports (at any depth of its code)."""
    package = module.split(".") if path.name == "__init__.py" else module.split(".")[:-1]
    found = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = package[: len(package) - (node.level - 1)] if node.level else []
            target = ".".join(base + ([node.module] if node.module else []))
            names = [target] + [f"{target}.{a.name}" for a in node.names]
        else:
            continue
        found |= {n for n in names if n in MODULES and n != module and not module.startswith(n + ".")}
    return found


GRAPH = {m: _imports(m, p) for m, p in MODULES.items()}


def _part(module: str) -> str:
    rest = module.split(".")[1:]
    if rest[:2] == ["planners", "registry"]:
        return "planners.registry"
    return rest[0] if rest else ""


def test_the_package_has_no_import_cycles():
    state: dict[str, int] = {}
    cycles = []

    def visit(m: str, stack: list[str]) -> None:
        state[m] = 1
        for t in sorted(GRAPH[m]):
            if state.get(t) == 1:
                cycles.append(stack[stack.index(t):] + [t])
            elif t not in state:
                visit(t, stack + [t])
        state[m] = 2

    for m in sorted(GRAPH):
        if m not in state:
            visit(m, [m])
    assert not cycles, [" -> ".join(c) for c in cycles]


@pytest.mark.parametrize("layer", sorted(BELOW))
def test_each_layer_imports_only_the_layers_below_it(layer):
    allowed = BELOW[layer]
    wrong = sorted(f"{m} imports {t}" for m, ts in GRAPH.items() if _part(m).split(".")[0] == layer
                   for t in ts if _part(t) not in allowed and _part(t).split(".")[0] not in allowed)
    assert not wrong


FORBIDDEN_MODULES = ("matplotlib", "jpype", "orekit_jpype", "org", "java", "rerun")
WRITING_CALLS = {"write_text", "write_bytes", "to_csv", "to_parquet", "to_json", "savefig",
                 "mkdir", "touch", "dump"}


def test_planners_are_pure():
    offences = []
    for module, path in MODULES.items():
        if not module.startswith("validation.planners"):
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                roots = [a.name.split(".")[0] for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                roots = [node.module.split(".")[0]]
            else:
                roots = []
            offences += [f"{module} imports {r}" for r in roots if r in FORBIDDEN_MODULES]
            if isinstance(node, ast.Call):
                f = node.func
                if isinstance(f, ast.Attribute) and f.attr in WRITING_CALLS:
                    offences.append(f"{module} calls .{f.attr}()")
                if isinstance(f, ast.Name) and f.id == "open" and any(
                        isinstance(a, ast.Constant) and isinstance(a.value, str) and set(a.value) & set("wax+")
                        for a in node.args[1:2] + [k.value for k in node.keywords if k.arg == "mode"]):
                    offences.append(f"{module} opens a file for writing")
        assert not any(t.startswith(("validation.orekit", "validation.runs", "validation.reports"))
                       for t in GRAPH[module]), module
    assert not offences


def test_the_orekit_layer_takes_plain_values_not_the_schema():
    """orekit/ is built from orekit.spec values; runs.specs is the one place that makes them."""
    schema = "validation.config.scenario"
    assert not sorted(m for m in GRAPH if m.startswith("validation.orekit") and schema in GRAPH[m])
    specs = {"DensitySpec", "SpacecraftSpec", "IntegratorSpec", "ForceModelSpec", "OrbitSpec"}
    makers = sorted({m for m, path in MODULES.items() for node in ast.walk(ast.parse(path.read_text()))
                     if isinstance(node, ast.Call) and isinstance(node.func, ast.Name)
                     and node.func.id in specs})
    assert makers == ["validation.runs.specs"]


@pytest.mark.parametrize("package", ["validation", "validation.planners.li_mason",
                                     "validation.planners.sin2017"])
def test_every_lazy_public_name_resolves(package):
    """The packages that import their public names on first use (config.lazy) name each one
    where it lives: a typo would surface only when a user imports it."""
    import importlib

    module = importlib.import_module(package)
    assert module.__all__ and set(module.__all__) <= set(dir(module))
    for name in module.__all__:
        assert getattr(module, name) is not None, name
    with pytest.raises(AttributeError, match="no attribute 'not_a_name'"):
        module.not_a_name


def test_a_replay_loads_no_planner_solver():
    """A run folder's replay and comparison import the planner packages' models, not their
    solvers: scipy.optimize, scipy.integrate and CasADi are 0.7 s of a fresh `dragval run`
    (reports/benchmarks.md) and load only when a planner or a lifetime integral needs them."""
    import subprocess
    import sys

    code = ("import sys; import validation.runs.pipeline, validation.runs.folder, "
            "validation.runs.comparison, validation.runs.figures; "
            "print(sorted(m for m in ('scipy.optimize', 'scipy.integrate', 'casadi') "
            "if m in sys.modules))")
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          check=True, cwd=PACKAGE.parent)
    assert done.stdout.strip() == "[]", done.stdout
