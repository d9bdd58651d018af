"""The shipped JSON Schemas against the files: every shipped model, study and example validates,
each names its own schema on its first line, and on the broken files the schema and the reader
agree on what is wrong, where a schema can say it (unknown keys, missing keys, values not allowed,
wrong types; not bounds on quantities with units, nor checks across keys)."""
from __future__ import annotations

import json
import re
from pathlib import Path

import jsonschema
import pytest
import yaml

from pantocat.studies import formats
from pantocat.studies.check import check_file, kind_of
from tests.conftest import ROOT

SHIPPED = sorted([*(ROOT / "models").glob("*/*.yaml"), *(ROOT / "studies").glob("*.yaml")])
BAD = sorted([*(ROOT / "tests" / "data" / "bad").glob("*.yaml"), *(ROOT / "tests" / "data" / "bad-check").glob("*.yaml")])
# reader messages of the kinds a JSON Schema expresses
EXPRESSIBLE = re.compile(r"unknown key|missing required key|allowed values|expected a mapping|expected text|"
                         r"expected true or false|expected a whole number|needs a value and its provenance|"
                         r"needs a unit|does not start with a number")
_SCHEMA_LINE = re.compile(r"^# yaml-language-server: \$schema=(\S+)$")


def _judged(path: Path) -> bool:
    """A broken file the schema judges: YAML that parses to a mapping and no variant (a variant's
    problems name the merged model's keys, bodies[lower_rod], not the file's)."""
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError:
        return False
    return isinstance(data, dict) and "variant_of" not in data


JUDGED = [p for p in BAD if _judged(p)]


def validator(file_kind: str) -> jsonschema.Draft202012Validator:
    schema = json.loads(formats.schema_file(file_kind).read_text())
    return jsonschema.Draft202012Validator(schema)


def _leaves(error: jsonschema.ValidationError):
    """The innermost errors of an anyOf (a null alternative aside)."""
    if error.context:
        for sub in error.context:
            if not (sub.validator == "type" and sub.validator_value == "null"):
                yield from _leaves(sub)
    else:
        yield error


def _reader_path(path) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else str(p))
    return out


def schema_problems(file_kind: str, data) -> set[str]:
    """Key paths the schema finds wrong, spelt as the reader spells them."""
    out = set()
    for error in validator(file_kind).iter_errors(data):
        for leaf in _leaves(error):
            base = _reader_path(leaf.absolute_path)
            if "propertyNames" in leaf.absolute_schema_path:   # a key this mapping's type does not have
                out.add(f"{base}.{leaf.instance}" if base else str(leaf.instance))
            elif leaf.validator == "additionalProperties":
                extra = set(leaf.instance) - set(leaf.schema.get("properties", {}))
                out |= {f"{base}.{k}" if base else str(k) for k in extra}
            elif leaf.validator == "required":
                missing = re.findall(r"'([^']+)' is a required property", leaf.message)
                out |= {f"{base}.{k}" if base else k for k in missing}
            else:
                out.add(base)
    return out


@pytest.mark.parametrize("path", SHIPPED + [p for f in formats.FORMATS for p in formats.examples(f.kind)],
                         ids=lambda p: p.name)
def test_every_shipped_file_validates_against_the_schema_it_names(path):
    first = path.read_text().splitlines()[0]
    named = _SCHEMA_LINE.match(first)
    assert named, f"{path.name}: no '# yaml-language-server: $schema=' first line"
    data = yaml.safe_load(path.read_text())
    kind = kind_of(data)
    target = (path.parent / named.group(1)).resolve()
    assert target == formats.schema_file(kind).resolve(), (path.name, target)
    errors = [f"{list(e.absolute_path)}: {e.message[:200]}" for e in validator(kind).iter_errors(data)]
    assert not errors, errors


def test_the_schemas_refuse_what_they_can_express():
    good = yaml.safe_load((ROOT / "models" / "catenaries" / "en50318-2002.yaml").read_text())
    assert schema_problems("catenary", good) == set()
    assert schema_problems("catenary", {**good, "colour": "red"}) == {"colour"}
    assert schema_problems("catenary", {**good, "type": "suspended"}) == {"type"}
    wire = dict(good["contact_wire"])
    del wire["tension"]
    assert schema_problems("catenary", {**good, "contact_wire": wire}) == {"contact_wire.tension"}
    sim = {"catenary": "x", "pantographs": [{"model": "y", "start": 300}], "speed": "300 km/h"}
    assert schema_problems("simulation", sim) == {"pantographs[0].start"}   # a length needs a unit


def test_the_keys_a_mapping_may_have_follow_its_type():
    lumped = yaml.safe_load((ROOT / "models" / "pantographs" / "benchmark-3mass-two-strips-mechanical.yaml").read_text())
    assert schema_problems("pantograph", lumped) == set()
    head = {**lumped["head_suspension"], "orifice": {"value": "1e-8 m**3/(s*Pa)", "provenance": "assumed"}}
    assert schema_problems("pantograph", {**lumped, "head_suspension": head}) == {"head_suspension.orifice"}
    pneumatic = {**lumped["head_suspension"], "type": "pneumatic"}
    assert "head_suspension.piston_area" in schema_problems("pantograph", {**lumped, "head_suspension": pneumatic})


def test_a_variant_may_leave_out_and_remove_keys_but_not_misspell_them():
    variant = {"variant_of": "generic-highspeed-multibody", "head": {"strips": [{"name": "front", "remove": True}]},
               "aerodynamic": None}
    assert schema_problems("pantograph", variant) == set()
    assert schema_problems("pantograph", {**variant, "bodys": []}) != set()


def _tree_node(kind: str, path: str):
    """The described key at a reader's path (indices and user names as the tree spells them)."""
    node = formats.key_tree(kind)
    for seg in re.sub(r"\[\d+\]", ".[]", path).split("."):
        if not seg:
            continue
        node = node.children.get(seg) or node.children.get("*")
        if node is None:
            return None
    return node


def expressible(kind: str, path: str, message: str) -> bool:
    """A reader's problem a schema can state: an unknown key; a key missing that every form of its
    mapping needs (not one of either/or keys, nor one a wrong 'type' asked for); a value of the
    wrong type, or not allowed, at a key whose type does not depend on another key's value."""
    if "unknown key" in message:
        return True
    node = _tree_node(kind, path)
    if node is None:
        return False
    if "missing required key" in message:
        return node.required
    return bool(set(node.kinds) - {"any"}) and bool(EXPRESSIBLE.search(message))


def _reader_problems(path: Path) -> tuple[set[str], set[str]]:
    """The reader's problems in the file itself: all, and those a schema can state."""
    result = check_file(path)
    data = yaml.safe_load(path.read_text())
    kind = data.get("type", "lumped") if result.kind == "pantograph" else result.kind
    mine = [p for p in result.problems if p.file == str(path) and p.path]
    return {p.path for p in mine}, {p.path for p in mine if expressible(kind, p.path, p.message)}


def _near(a: str, b: str) -> bool:
    return a == b or a.startswith(b + ".") or a.startswith(b + "[") or b.startswith(a + ".") or b.startswith(a + "[")


@pytest.mark.parametrize("path", JUDGED, ids=lambda p: p.name)
def test_on_a_broken_file_the_schema_and_the_reader_agree(path):
    reader, stated = _reader_problems(path)
    schema = schema_problems(check_file(path).kind, yaml.safe_load(path.read_text()))
    missed = {p for p in stated if not any(_near(p, s) for s in schema)}
    assert not missed, f"the reader finds {missed}, the schema does not (schema: {schema})"
    extra = {s for s in schema if not any(_near(s, p) for p in reader)}
    assert not extra, f"the schema finds {extra}, the reader does not (reader: {reader})"


def test_the_broken_files_of_check_are_broken():
    own = [p for p in BAD if p.parent.name == "bad-check"]
    assert len(own) >= 7 and len([p for p in own if p in JUDGED]) >= 5
    for path in own:
        assert check_file(path).problems, path.name


@pytest.mark.parametrize("file_kind", formats.FILE_KINDS)
def test_each_shipped_schema_is_a_valid_json_schema(file_kind):
    schema = json.loads(formats.schema_file(file_kind).read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema["$schema"].endswith("2020-12/schema")
