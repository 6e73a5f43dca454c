"""Every class, function, method and property of the extension's submodules has a doc string
of its own (what it is; for a quantity its unit and, for an array, its shape)."""

from __future__ import annotations

import importlib
import inspect
import re
from types import SimpleNamespace

import pytest

SUBMODULES = ["physics", "body", "control", "scene", "vision", "learn", "touch", "experiment"]

# pybind11's own members of an enum: its value's name and number.
ENUM_OWN = {"name", "value"}


def is_enum(cls: type) -> bool:
    return "__members__" in cls.__dict__ and "__entries" in cls.__dict__


def class_doc_missing(cls: type) -> bool:
    doc = cls.__dict__.get("__doc__")
    if not isinstance(doc, str):  # an enum's is a property that lists the values after it
        doc = cls.__doc__ if is_enum(cls) else ""
    doc = doc or ""
    if is_enum(cls):
        doc = doc.split("Members:", 1)[0]  # pybind11 writes the values' list after the doc
    return not doc.strip()


def function_doc_missing(f: object) -> bool:
    """A pybind11 function's __doc__ is its signature line, a blank line and the doc; an
    overloaded one's is "Overloaded function." then each overload numbered, each with its
    own signature and doc. True when one of them has no text beyond its signature."""
    doc = getattr(f, "__doc__", None) or ""
    lines = doc.strip("\n").split("\n")
    if len(lines) > 1 and lines[1] == "Overloaded function.":
        overloads = re.split(r"^\d+\. ", "\n".join(lines[2:]), flags=re.M)[1:]
        return not overloads or any(
            not o.split("\n", 1)[1:] or not o.split("\n", 1)[1].strip() for o in overloads
        )
    name = getattr(f, "__name__", "")
    if name and lines[0].startswith(name + "("):  # a signature line
        lines = lines[1:]
    return not "\n".join(lines).strip()


def property_doc_missing(p: property) -> bool:
    return not (p.__doc__ or "").strip()


def undocumented(prefix: str, cls: type) -> list[str]:
    """The names of `cls` and of its own members that have no doc."""
    missing = [prefix] if class_doc_missing(cls) else []
    enum = is_enum(cls)
    for name, member in cls.__dict__.items():
        if name.startswith("_") or (enum and name in ENUM_OWN):
            continue
        where = f"{prefix}.{name}"
        if isinstance(member, (staticmethod, classmethod)):
            member = member.__func__
        if isinstance(member, property):
            if property_doc_missing(member):
                missing.append(where)
        elif inspect.isclass(member):
            missing += undocumented(where, member)
        elif callable(member):
            if function_doc_missing(member):
                missing.append(where + "()")
        # anything else (an enum's values, a constant) carries no doc of its own
    return missing


@pytest.mark.parametrize("submodule", SUBMODULES)
def test_every_public_name_has_a_doc_string(submodule: str) -> None:
    module = importlib.import_module(f"graspling.{submodule}")
    names = sorted(n for n in dir(module) if not n.startswith("_"))
    assert names, f"graspling.{submodule} has no public names"
    missing: list[str] = []
    for name in names:
        obj = getattr(module, name)
        if inspect.ismodule(obj):
            continue
        if inspect.isclass(obj):
            missing += undocumented(name, obj)
        elif callable(obj) and function_doc_missing(obj):
            missing.append(name + "()")
    assert not missing, (
        f"graspling.{submodule}: {len(missing)} names without a doc string:\n  "
        + "\n  ".join(missing)
    )


def test_the_checks_tell_a_doc_from_a_signature() -> None:
    def f(doc: str) -> SimpleNamespace:
        return SimpleNamespace(__doc__=doc, __name__="f")

    assert function_doc_missing(f("f(x: int) -> int\n"))
    assert not function_doc_missing(f("f(x: int) -> int\n\nThe doc.\n"))
    two = (
        "f(*args, **kwargs)\nOverloaded function.\n\n1. f(x: int) -> int\n\nOne.\n\n2. f() -> int\n"
    )
    assert function_doc_missing(f(two))
    assert not function_doc_missing(f(two + "\nTwo.\n"))
