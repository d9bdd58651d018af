"""Pantograph files as variants of another (``variant_of:``, issue 12): the merge rules, the errors
(missing base, cycle, a typo in a variant) with the variant's file and key, and the shipped
variants read exactly as the full copies they replaced, reduced-model cache keys included."""
import dataclasses
import json
import types
from pathlib import Path

import pytest
import yaml

from pantocat.config.pantograph import load_pantograph
from pantocat.config.simulation import load_simulation
from pantocat.config.variants import load_resolved
from pantocat.errors import ConfigError
from pantocat.pantograph import reduced_cache
from pantocat.studies.optimise import best_pantograph_yaml
from pantocat.studies.parameters import apply
from pantocat.studies.run import resolved_configuration
from tests.conftest import run_cli
from tests.conftest import MODELS, ROOT, STUDIES

PANTOS = MODELS / "pantographs"
RIGID = PANTOS / "generic-highspeed-multibody.yaml"
# the files as they were before they became variants (git show main:models/pantographs/<file>)
FULL_COPIES = ROOT / "tests" / "data" / "full-copies"
VARIANTS = ["generic-highspeed-multibody-flexible-rods.yaml", "generic-highspeed-multibody-flexible-partial.yaml",
            "generic-highspeed-multibody-flexible-full.yaml", "generic-highspeed-multibody-pneumatic.yaml",
            "generic-highspeed-multibody-bushings.yaml"]


def _write(folder: Path, files: dict[str, dict]) -> None:
    for name, data in files.items():
        (folder / name).write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")


def _problems(path) -> list[str]:
    with pytest.raises(ConfigError) as exc:
        load_pantograph(path)
    return [str(p) for p in exc.value.problems]


BASE = {"a": {"x": 1, "y": {"deep": 2, "keep": 3}}, "drop": 5, "table": [{"v": 1}, {"v": 2}], "ids": [1, 2],
        "items": [{"name": "p", "m": 1, "k": 2}, {"name": "q", "m": 3}, {"name": "r", "m": 4}]}


def test_mappings_merge_named_items_merge_by_name_and_other_lists_replace(tmp_path):
    _write(tmp_path, {"base.yaml": BASE, "v.yaml": {
        "variant_of": "base.yaml", "a": {"y": {"deep": 20}, "z": 9}, "drop": None, "table": [{"v": 7}],
        "ids": [3], "items": [{"name": "q", "m": 30, "new": 1}, {"name": "s", "m": 5}, {"name": "p", "k": None},
                              {"name": "r", "remove": True}]}})
    r = load_resolved(tmp_path / "v.yaml")
    assert r.data == {"a": {"x": 1, "y": {"deep": 20, "keep": 3}, "z": 9}, "table": [{"v": 7}], "ids": [3],
                      "items": [{"name": "p", "m": 1}, {"name": "q", "m": 30, "new": 1}, {"name": "s", "m": 5}]}
    assert r.chain == (str(tmp_path / "v.yaml"), str(tmp_path / "base.yaml")) and r.is_variant
    assert list(r.data["items"][1]) == ["name", "m", "new"]   # a merged item keeps the base's key order


def test_a_variant_of_a_variant_applies_both_in_turn_and_anchors_become_separate_values(tmp_path):
    _write(tmp_path, {"base.yaml": BASE, "mid.yaml": {"variant_of": "base.yaml", "drop": 6,
                                                     "items": [{"name": "q", "m": 8}]}})
    (tmp_path / "top.yaml").write_text("variant_of: mid.yaml\nitems: [{name: q, k: &k {v: 1}}, {name: p, k: *k}]\n")
    r = load_resolved(tmp_path / "top.yaml")
    assert r.data["drop"] == 6 and r.data["items"][1] == {"name": "q", "m": 8, "k": {"v": 1}}
    assert r.data["items"][0]["k"] is not r.data["items"][1]["k"]   # editing one leaves the other
    assert [Path(f).name for f in r.chain] == ["top.yaml", "mid.yaml", "base.yaml"]


@pytest.mark.parametrize("variant, expected", [
    ({"variant_of": "no-such-base.yaml"}, "v.yaml: variant_of: base file 'no-such-base.yaml' not found"),
    ({"variant_of": "list.yaml"}, "v.yaml: variant_of: base file {tmp}/list.yaml: expected a mapping of keys"),
    ({"variant_of": ["base.yaml"]}, "v.yaml: variant_of: expected the name of the base file"),
    ({"variant_of": "v.yaml"}, "v.yaml: variant_of: the variants form a cycle: v.yaml -> v.yaml"),
    ({"variant_of": "loop.yaml"}, "loop.yaml: variant_of: the variants form a cycle: v.yaml -> loop.yaml -> v.yaml"),
    ({"variant_of": "base.yaml", "drops": None}, "v.yaml: drops: 'drops: null' removes a key of the base file, "
                                                 "which has no 'drops' here"),
    ({"variant_of": "base.yaml", "items": [{"name": "t", "remove": True}]},
     "v.yaml: items[0]: no item 't' in the base to remove; items: p, q, r"),
    ({"variant_of": "base.yaml", "items": [{"name": "p", "remove": True, "m": 1}]},
     "v.yaml: items[0].remove: to remove an item give only its name and 'remove: true'"),
    ({"variant_of": "base.yaml", "items": [{"m": 1}]}, "v.yaml: items[0]: the base's items here are named (p, q, r)"),
    ({"variant_of": "base.yaml", "items": [{"name": "p"}, {"name": "p"}]}, "v.yaml: items[1]: 'p' is named twice"),
])
def test_a_bad_variant_is_refused_naming_the_variant_file_and_key(tmp_path, variant, expected):
    _write(tmp_path, {"base.yaml": BASE, "v.yaml": variant, "loop.yaml": {"variant_of": "v.yaml"}})
    (tmp_path / "list.yaml").write_text("- 1\n")
    with pytest.raises(ConfigError) as exc:
        load_resolved(tmp_path / "v.yaml")
    assert any(expected.format(tmp=tmp_path) in str(p) for p in exc.value.problems), exc.value


def test_a_typo_in_a_variant_is_the_usual_unknown_key_naming_the_variant_and_its_base(tmp_path):
    (tmp_path / "v.yaml").write_text(f"variant_of: {RIGID}\nbodies:\n  - name: lower_rod\n"
                                     "    mas: {value: 3 kg, provenance: assumed}\n")
    (problem,) = _problems(tmp_path / "v.yaml")
    assert problem.startswith(f"{tmp_path / 'v.yaml'} (a variant of generic-highspeed-multibody.yaml): "
                              "bodies[lower_rod].mas: unknown key 'mas'; allowed keys here: centre_of_mass,")


def test_a_variant_may_name_a_shipped_base_and_its_values_are_checked_as_usual(tmp_path):
    (tmp_path / "v.yaml").write_text("variant_of: generic-highspeed-multibody\nname: my variant\n"
                                     "head:\n  strips: [{name: rear, mass: {value: 2.5 kg, provenance: assumed}}]\n")
    m = load_pantograph(tmp_path / "v.yaml")
    assert m.name == "my variant" and m.file == str(tmp_path / "v.yaml")
    assert [s.mass for s in m.strip_bodies] == [1.8, 2.5]
    (tmp_path / "v.yaml").write_text("variant_of: generic-highspeed-multibody\nbodies: [{name: bow, mass: null}]\n")
    assert _problems(tmp_path / "v.yaml") == [f"{tmp_path / 'v.yaml'} (a variant of generic-highspeed-multibody.yaml): "
                                              "bodies[bow].mass: missing required key"]


def test_a_bad_variant_through_the_cli_exits_2_with_one_message_and_writes_nothing(tmp_path):
    (tmp_path / "v.yaml").write_text("variant_of: generic-highspeed-multibdy.yaml\n")
    r = run_cli("static-force", "v.yaml", "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2 and "Traceback" not in r.stderr
    assert "v.yaml: variant_of: base file 'generic-highspeed-multibdy.yaml' not found" in r.stderr, r.stderr
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("name", VARIANTS)
def test_each_shipped_variant_reads_as_the_full_copy_it_replaced(name):
    new, old = load_pantograph(PANTOS / name), load_pantograph(FULL_COPIES / name)
    assert load_resolved(PANTOS / name).is_variant
    assert dataclasses.replace(old, file=new.file) == new   # every field, the flexible body specs included
    assert new.provenance == old.provenance                 # not part of ==


@pytest.mark.parametrize("name", [n for n in VARIANTS if "flexible" in n])
def test_the_reduced_models_of_a_variant_keep_their_cache_keys(name):
    def keys(model) -> dict[str, str]:
        return {b.name: reduced_cache.cache_key(b.flexible.fe_inputs()) for b in model.bodies if b.flexible}

    new = keys(load_pantograph(PANTOS / name))
    assert new and new == keys(load_pantograph(FULL_COPIES / name))   # no FE model is rebuilt


def test_a_run_writes_the_merged_pantograph_into_its_resolved_configuration():
    cfg = load_simulation(STUDIES / "en50318-300kmh-multibody-flexible-3d.yaml")
    model = cfg.pantographs[0].model
    old = dataclasses.replace(load_pantograph(FULL_COPIES / Path(model.file).name), file=model.file)
    as_before = cfg.with_changes(pantographs=(dataclasses.replace(cfg.pantographs[0], model=old),))
    resolved = json.loads(json.dumps(resolved_configuration(cfg)))
    assert resolved == json.loads(json.dumps(resolved_configuration(as_before)))
    rod = next(b for b in resolved["pantographs"][0]["model"]["bodies"] if b["name"] == "lower_rod")
    assert rod["kind"] == "flexible" and rod["flexible"]["outer_diameter"] == pytest.approx(0.03)


def test_parameter_paths_change_a_variant_as_they_changed_its_full_copy():
    cfg = load_simulation(STUDIES / "en50318-300kmh-multibody.yaml")
    name, path = "generic-highspeed-multibody-pneumatic.yaml", "pantograph.strip_bodies.front.suspension.stiffness"
    old = dataclasses.replace(load_pantograph(FULL_COPIES / name), file=str(PANTOS / name))
    on = [cfg.with_changes(pantographs=(dataclasses.replace(cfg.pantographs[0], model=m),))
          for m in (load_pantograph(PANTOS / name), old)]
    changed = [apply(c, path, "500 N/m", "s.yaml", "parameters") for c in on]
    assert changed[0] == changed[1] and changed[0].pantographs[0].model.strip_bodies[0].suspension.stiffness == 500.0


def test_the_best_design_of_an_optimised_variant_is_written_as_a_file_that_stands_alone(tmp_path):
    model = load_pantograph(PANTOS / "generic-highspeed-multibody-pneumatic.yaml")
    opt = types.SimpleNamespace(file="opt.yaml", base=types.SimpleNamespace(
        pantographs=[types.SimpleNamespace(model=model)]))
    result = {"optimisation": "o", "best": {"parameters": {"pantograph.bodies.bow.mass": "7 kg"}}}
    (tmp_path / "best.yaml").write_text(best_pantograph_yaml(opt, result))
    best = load_pantograph(tmp_path / "best.yaml")
    assert "variant_of" not in (tmp_path / "best.yaml").read_text()
    assert best.body("bow").mass == 7.0
    assert dataclasses.replace(best, file=model.file, name=model.name, bodies=model.bodies) == model
