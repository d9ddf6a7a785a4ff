"""python/soarsim/_core.pyi, the type stubs, against the module itself: every
public name, and every parameter with its default."""

import ast
import inspect
import os

import soarsim._core as core
from conftest import source

STUB = ast.parse(open(source("python", "soarsim", "_core.pyi")).read())


def parameters(doc):
    """[(name, default or None)] from pybind11's signature line 'f(a: int, b: str = 'x') -> ...'."""
    line = doc.splitlines()[0]
    inside = line[line.index("(") + 1:line.rindex(") ->")]
    out, depth, part = [], 0, ""
    for c in inside + ",":
        depth += c in "[(" and 1 or (c in "])" and -1 or 0)
        if c == "," and depth == 0:
            if part.strip():
                name, _, rest = part.strip().partition(":")
                default = rest.partition(" = ")[2] or None
                out.append((name.strip(), None if default is None else ast.literal_eval(default)))
            part = ""
        else:
            part += c
    return [p for p in out if p[0] != "self"]


def stub_parameters(fn):
    args = fn.args.args
    defaults = [None] * (len(args) - len(fn.args.defaults)) + [ast.literal_eval(d) for d in fn.args.defaults]
    return [(a.arg, d) for a, d in zip(args, defaults) if a.arg != "self"]


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_every_public_function_has_its_stub_with_the_same_parameters():
    stubs = {f.name: f for f in STUB.body if isinstance(f, ast.FunctionDef)}
    functions = {n for n in public(core) if inspect.isbuiltin(getattr(core, n))}
    assert functions == set(stubs)
    for name in functions:
        assert parameters(getattr(core, name).__doc__) == stub_parameters(stubs[name]), name


def test_every_class_has_its_stub_with_the_same_members_and_parameters():
    classes = {c.name: c for c in STUB.body if isinstance(c, ast.ClassDef)}
    assert {n for n in public(core) if isinstance(getattr(core, n), type)} == set(classes)
    for name in ("Scenario", "Simulation"):
        cls = getattr(core, name)
        members = {f.name: f for f in classes[name].body if isinstance(f, ast.FunctionDef)}
        assert public(cls) == set(members) - {"__init__"}, name
        for m, fn in members.items():
            attr = getattr(cls, m)
            if isinstance(attr, property):
                assert any(isinstance(d, ast.Name) and d.id == "property" for d in fn.decorator_list), m
            else:
                assert parameters(attr.__doc__) == stub_parameters(fn), (name, m)


def test_the_package_ships_its_stubs():
    package = os.path.dirname(__import__("soarsim").__file__)
    assert os.path.isfile(os.path.join(package, "_core.pyi"))
    assert os.path.isfile(os.path.join(package, "py.typed"))
