"""The file reference and the JSON Schemas come from the readers and cannot drift from them: every
key a reader names in its source is described, in the reference and in the schema alike; every
described key has a meaning; the committed files are what the readers generate now."""
from __future__ import annotations

import ast
import re

import pytest

from pantocat.config import describe
from pantocat.config import schema as sch
from pantocat.studies import formats
from tests.conftest import ROOT

READER_METHODS = {"quantity", "parameter", "quantity_list", "integer", "number", "choice", "string", "flag",
                  "section", "sections", "has"}
READER_SOURCES = [*sorted((ROOT / "pantocat" / "config").glob("*.py")),
                  *(ROOT / "pantocat" / "studies" / f"{m}.py" for m in ("sweep", "optimise", "validation"))]
# keys a reader names that are not keys of a file: the inside of a physical parameter (the
# 'parameter' row describes it) and the reader's own wrapper of a horn point
INTERNAL = {"value", "xy"}


def literal_keys() -> dict[str, set[str]]:
    """Every key name a reader asks for by a literal in its source: name -> modules."""
    out: dict[str, set[str]] = {}
    for path in READER_SOURCES:
        for node in ast.walk(ast.parse(path.read_text())):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr in READER_METHODS
                    and node.args and isinstance(node.args[0], ast.Constant) and isinstance(node.args[0].value, str)):
                out.setdefault(node.args[0].value, set()).add(path.name)
    return out


def described() -> dict[str, list[sch.Key]]:
    return {f.kind: list(formats.key_tree(f.kind).walk()) for f in formats.FORMATS}


def schema_paths(schema: dict, prefix: str = "") -> set[str]:
    """Every key path a JSON Schema describes (through if/then/else, anyOf, items)."""
    out: set[str] = set()
    if not isinstance(schema, dict) or set(schema.get("properties", {})) == {"value", "provenance", "source"}:
        return out   # a physical parameter: described by its own row
    for key, sub in schema.get("properties", {}).items():
        path = f"{prefix}.{key}" if prefix else key
        out.add(path)
        out |= schema_paths(sub, path)
    extra = schema.get("additionalProperties")
    if isinstance(extra, dict) and extra:
        path = f"{prefix}.<name>" if prefix else "<name>"
        out.add(path)
        out |= schema_paths(extra, path)
    if isinstance(schema.get("items"), dict):
        out |= schema_paths(schema["items"], prefix + "[]")
    for key in ("then", "else"):
        if key in schema:
            out |= schema_paths(schema[key], prefix)
    for sub in schema.get("anyOf", []):
        if sub != sch.REMOVE:   # a variant's {name: x, remove: true}
            out |= schema_paths(sub, prefix)
    return out


def test_every_key_named_in_a_readers_source_is_described():
    leaves = {k.segments[-1] for keys in described().values() for k in keys}
    missing = {k: sorted(m) for k, m in literal_keys().items() if k not in leaves | INTERNAL}
    assert not missing, f"keys no file of the corpus reaches (add a pantocat/schemas/examples file): {missing}"
    assert len(literal_keys()) > 150   # the scan sees the readers (it is not looking at nothing)


def test_the_reference_and_the_schemas_list_the_same_keys_as_the_readers():
    text = (ROOT / "docs" / "file-reference.md").read_text()
    for fk in formats.FILE_KINDS:
        in_schema = schema_paths(formats.json_schema(fk)) - {"variant_of"}
        read = {k.path for f in formats.FORMATS if f.file_kind == fk for k in described()[f.kind]
                if k.segments[-1] != sch.ITEMS}
        assert read == in_schema, (fk, sorted(read ^ in_schema))
        for path in read:
            assert f"| `{path}` |" in text, (fk, path)


def test_every_key_has_a_meaning_and_every_meaning_is_used():
    used: set[str] = set()
    for kind, keys in described().items():
        for k in keys:
            if not k.kinds:
                continue   # the items of a list: their keys are described
            found = describe.lookup(kind, k.segments)
            assert found, f"{kind}: {k.path} has no meaning in pantocat/config/describe.py"
            used.add(found[0])
    tables = {f"{kind}:{key}" for kind, t in describe.MEANINGS.items() for key in t}
    tables |= {f"common:{key}" for key in describe.COMMON}
    assert not tables - used, f"meanings no key uses: {sorted(tables - used)}"


def test_every_default_is_one_value_or_explained():
    for kind, keys in described().items():
        for k in keys:
            assert sch.default_text(kind, k) != "varies", f"{kind}: {k.path} defaults to {k.defaults}"


def test_keys_only_a_3d_run_uses_are_marked():
    keys = {k.path: describe.meaning("catenary", k.segments) for k in described()["catenary"]}
    assert keys["stagger"].startswith(describe.THREE_D)
    assert keys["steady_arms.lateral_stiffness"].startswith(describe.THREE_D)
    assert not keys["contact_wire.tension"].startswith(describe.THREE_D)


def test_the_committed_reference_and_schemas_are_current():
    assert (ROOT / "docs" / "file-reference.md").read_text() == formats.reference_markdown(), \
        "docs/file-reference.md is stale: python docs/scripts/file_reference.py"
    for fk in formats.FILE_KINDS:
        assert formats.schema_file(fk).read_text() == sch.dumps(formats.json_schema(fk)), \
            f"{formats.schema_file(fk)} is stale: python docs/scripts/file_reference.py"


def test_the_reference_gives_unit_default_and_bounds_from_the_reader():
    rows = {line.split("|")[1].strip(): line for line in (ROOT / "docs" / "file-reference.md").read_text().splitlines()
            if line.startswith("| `")}
    tension = rows["`contact_wire.tension`"]
    assert "[`N`]" in tension and "**required**" in tension and "> 0 N" in tension
    time_step = next(v for k, v in rows.items() if k == "`solver.time_step`")
    assert "0.001 s" in time_step and "<= 0.05 s" in time_step


def test_a_minimal_and_a_full_example_per_kind_load():
    for fmt in formats.FORMATS:
        names = [p.stem for p in formats.examples(fmt.kind)]
        assert f"{fmt.kind}-minimal" in names
        assert f"{fmt.kind}-full" in names or fmt.kind in formats.FULL_SHIPPED
        for p in formats.examples(fmt.kind):
            fmt.load(str(p))   # raises ConfigError naming the file and key


@pytest.mark.parametrize("kind", ["simulation", "sweep"])
def test_kind_of_recognises_every_shipped_study(kind):
    assert formats.BY_KIND[kind].shipped(), kind


def test_the_objectives_allowed_in_the_schema_are_the_optimisers():
    from pantocat.studies.optimise import OBJECTIVES

    enum = describe.SCHEMAS["optimisation"]["objective"]["anyOf"][0]["enum"]
    assert tuple(enum) == OBJECTIVES


def test_the_key_tree_sees_either_or_keys_as_optional():
    keys = {k.path: k for k in described()["catenary"]}
    assert not keys["spans.count"].required and not keys["spans.lengths"].required
    assert keys["contact_wire.tension"].required
    assert re.search(r"in its form", sch.default_text("catenary", keys["droppers.stiffness"]))


def test_a_validation_range_may_be_given_for_every_summary_quantity():
    from pantocat.post.summary import QUANTITIES
    from pantocat.studies.validation import UNITS

    assert tuple(UNITS) == QUANTITIES
