# python/footlab.pyi against the module: every function of every submodule is in the stub, with
# the parameters of its binding (names, order, keyword-only marker), so that editors complete
# what the module really takes.
import ast
import re

import footlab
from conftest import SOURCE

STUB = SOURCE / "python" / "footlab.pyi"


def stub_functions():
    """{(submodule, name): [parameter names, "*" where keyword-only ones start]} of the stub."""
    out = {}
    for node in ast.parse(STUB.read_text()).body:
        if not isinstance(node, ast.ClassDef) or node.name == "InputError":
            continue
        for item in node.body:
            if isinstance(item, ast.FunctionDef):
                a = item.args
                names = [p.arg for p in a.posonlyargs + a.args]
                if a.kwonlyargs:
                    names += ["*"] + [p.arg for p in a.kwonlyargs]
                out[(node.name, item.name)] = names
    return out


def split_top_level(text):
    """`text` cut at the commas outside brackets and quotes."""
    parts, depth, quote, current = [], 0, None, ""
    for ch in text:
        if quote:
            quote = None if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch == "," and depth == 0:
            parts.append(current.strip())
            current = ""
            continue
        current += ch
    if current.strip():
        parts.append(current.strip())
    return parts


def binding_parameters(function):
    """The parameter names of a pybind11 function, from the signature line of its docstring."""
    first = function.__doc__.splitlines()[0]
    inside = re.match(r"^\w+\((.*)\) -> ", first).group(1)
    return [p if p == "*" else p.split(":")[0].strip() for p in split_top_level(inside)]


def test_the_stub_declares_every_binding_with_its_parameters():
    stub = stub_functions()
    found = 0
    for sub in ("automata", "reduce", "jumpgrid", "bounds", "wpg", "approx", "planners", "claims"):
        module = getattr(footlab, sub)
        for name in dir(module):
            f = getattr(module, name)
            if name.startswith("_") or type(f).__name__ != "builtin_function_or_method":
                continue
            assert (sub, name) in stub, f"footlab.{sub}.{name} is missing from footlab.pyi"
            assert stub[(sub, name)] == binding_parameters(f), f"footlab.{sub}.{name}"
            found += 1
    assert found >= 20
    for sub, name in stub:
        assert hasattr(getattr(footlab, sub), name), f"footlab.pyi declares footlab.{sub}.{name}, which the module lacks"
