"""Every kind of pantocat file, its reader, and the files its description is recorded from.

A kind's keys are what its reader asks for while reading the shipped files of that kind and the
examples in ``pantocat/schemas/examples`` (a minimal and a full file per kind, and a ``*-form-*``
file for each alternative way of writing a section). ``pantocat schema`` and
``docs/scripts/file_reference.py`` write the JSON Schemas and ``docs/file-reference.md`` from here.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path
from typing import Any, Callable

from ..config import schema as sch
from ..config.catenary import load_catenary
from ..config.fields import load_yaml_file
from ..config.pantograph import load_pantograph, pantograph_mapping
from ..config.registry import KINDS
from ..config.simulation import load_simulation
from ..config.switch import load_switch_line, load_switch_map, load_switch_study
from ..errors import ConfigError, Problem
from .check import kind_of
from .optimise import load_optimisation
from .sweep import load_sweep
from .tolerance import load_tolerance
from .validation import load_validation

SCHEMAS = Path(__file__).resolve().parent.parent / "schemas"
EXAMPLES = SCHEMAS / "examples"


@dataclass(frozen=True)
class Format:
    """One reader: ``kind`` (the describe tables' name), ``file_kind`` (its schema's name)."""

    kind: str
    file_kind: str
    title: str
    load: Callable[[str], Any]
    shipped: Callable[[], list[Path]]
    type_value: str = ""   # a variant of its file kind's schema: the value of ``type`` that selects it


def _pantographs(type_: str) -> Callable[[], list[Path]]:
    def files() -> list[Path]:
        return [p for p in sorted(KINDS["pantograph"].glob("*.yaml"))
                if pantograph_mapping(p).get("type", "lumped") == type_]
    return files


def _studies(kind: str) -> Callable[[], list[Path]]:
    return lambda: [p for p in sorted(KINDS["study"].glob("*.yaml")) if kind_of(load_yaml_file(p)) == kind]


FORMATS: tuple[Format, ...] = (
    Format("catenary", "catenary", "catenary model", load_catenary, lambda: sorted(KINDS["catenary"].glob("*.yaml"))),
    # a railway switch: a catenary file of its own type, shipped in its own folder
    Format("switch-line", "catenary", "catenary model, type: switch", load_switch_line,
           lambda: sorted(KINDS["catenary"].glob("switch/*.yaml")), type_value="switch"),
    Format("lumped", "pantograph", "pantograph model, type: lumped", load_pantograph, _pantographs("lumped")),
    Format("multibody", "pantograph", "pantograph model, type: multibody", load_pantograph, _pantographs("multibody")),
    Format("simulation", "simulation", "simulation file", load_simulation, _studies("simulation")),
    Format("sweep", "sweep", "sweep study", load_sweep, _studies("sweep")),
    Format("optimisation", "optimisation", "optimisation study", load_optimisation, _studies("optimisation")),
    Format("validation", "validation", "validation study", load_validation, _studies("validation")),
    # shipped in their own folder (a Monte Carlo is many runs, not one of the quick studies)
    Format("tolerance", "tolerance", "tolerance Monte Carlo study", load_tolerance,
           lambda: sorted(KINDS["study"].glob("tolerance/*.yaml"))),
    Format("switch", "switch", "switch study", load_switch_study, _studies("switch")),
    Format("switch-map", "switch-map", "switch map study", load_switch_map, _studies("switch-map")),
)
BY_KIND = {f.kind: f for f in FORMATS}
FILE_KINDS = tuple(dict.fromkeys(f.file_kind for f in FORMATS))


def examples(kind: str) -> list[Path]:
    # by role, not by prefix alone: the switch study's switch-minimal, the switch line's switch-line-minimal
    return sorted(p for p in EXAMPLES.glob(f"{kind}-*.yaml")
                  if p.stem[len(kind) + 1:] in ("minimal", "full") or p.stem[len(kind) + 1:].startswith("form-"))


def corpus(kind: str) -> list[str]:
    fmt = BY_KIND[kind]
    return [str(p) for p in [*fmt.shipped(), *examples(kind)]]


@lru_cache(maxsize=None)
def key_tree(kind: str) -> sch.Key:
    """Every key of a kind as its reader asks for it over the corpus."""
    files = corpus(kind)
    return sch.tree(sch.read_all(kind, BY_KIND[kind].load, files))


def json_schema(file_kind: str) -> dict:
    """The JSON Schema of a file kind (``pantograph``: lumped or multibody by ``type``, or a variant)."""
    fmts = [f for f in FORMATS if f.file_kind == file_kind]
    if not fmts:
        raise KeyError(file_kind)
    writers = {f.type_value or f.kind: sch.SchemaWriter(f.kind, key_tree(f.kind)) for f in fmts}
    title = fmts[0].title.split(",")[0]
    return sch.json_schema(title, writers, type_key="type", variants=file_kind == "pantograph")


def schema_file(file_kind: str) -> Path:
    return SCHEMAS / f"{file_kind}.schema.json"


FULL_SHIPPED = {"multibody": ("pantograph", "generic-highspeed-multibody.yaml")}
_WHERE = {"catenary": "models/catenaries/*.yaml", "pantograph": "models/pantographs/*.yaml",
          "simulation": "studies/*.yaml", "sweep": "studies/*.yaml", "optimisation": "studies/*.yaml",
          "validation": "studies/*.yaml", "tolerance": "studies/tolerance/*.yaml",
          "switch-line": "models/catenaries/switch/*.yaml", "switch": "studies/*.yaml",
          "switch-map": "studies/*.yaml"}
_INTRO = """# File reference

Every key of every pantocat file, generated from the readers themselves by
`python docs/scripts/file_reference.py` (`pantocat schema --markdown` prints it): the type, unit, default and
bounds of each key are what the reader asks for, so this page cannot drift from what `pantocat check` and
`pantocat run` accept (`tests/config/test_file_reference.py` fails when it is stale). Do not edit it by hand:
change a meaning in `pantocat/config/describe.py`.

- **quantity**: a number with its unit, `'300 km/h'`, `'20 kN'`, `'1.35 kg/m'` (converted to SI once); a
  bare number only where the unit is 1. The unit column gives the SI unit; any unit of the same dimension is
  taken.
- **parameter**: a physical value with its provenance, `{value: '1.35 kg/m', provenance: secondary, source:
  '...'}`; `provenance` is `published`, `secondary` or `assumed`.
- **default**: in SI units; *required*: the reader refuses the file without it; *in its form*: needed when
  that form of its section is used (the meaning names the alternatives); *none*: absent means not used.
- **3D only**: read always, used by a `dimensions: 3` run only (a planar run notes that it ignored it).
- A pantograph file may be a `variant_of:` another (`docs/multibody-pantograph.md`, "Variants").

Editors with a YAML language server validate and complete a file from its JSON Schema (`pantocat schema
KIND > KIND.schema.json`, or the ones shipped in `pantocat/schemas/`), named on the file's first line:

```yaml
# yaml-language-server: $schema=../../pantocat/schemas/catenary.schema.json
```

`pantocat check FILE...` reads any of these files and reports every problem at once; `pantocat new catenary
--from en50318-2002 --out my-line.yaml` starts a file of your own (`docs/own-line.md`).
"""


def _example_block(title: str, path: Path) -> list[str]:
    text = path.read_text(encoding="utf-8").rstrip("\n")
    return [f"#### {title}: `{path.name}`", "", "```yaml", text, "```", ""]


def reference_markdown() -> str:
    """``docs/file-reference.md``: one section per reader, its table and its examples."""
    out = [_INTRO]
    for fmt in FORMATS:
        out += [f"## {fmt.title[0].upper()}{fmt.title[1:]} (`{_WHERE.get(fmt.kind, _WHERE[fmt.file_kind])}`)", "",
                f"JSON Schema: `pantocat schema {fmt.file_kind}`.", "", sch.markdown(fmt.kind, key_tree(fmt.kind))]
        files = examples(fmt.kind)
        by_role = {"minimal": [p for p in files if p.stem.endswith("-minimal")],
                   "full": [p for p in files if p.stem.endswith("-full")],
                   "another form": [p for p in files if "-form-" in p.stem]}
        if fmt.kind in FULL_SHIPPED:
            kind, name = FULL_SHIPPED[fmt.kind]
            by_role["full"].append(KINDS[kind] / name)
        out += ["### Examples", ""]
        for role, paths in by_role.items():
            for p in paths:
                out += _example_block(role[0].upper() + role[1:], p)
    return "\n".join(out).rstrip("\n") + "\n"


def write_all(docs: Path) -> list[Path]:
    """Write the shipped JSON Schemas and ``docs/file-reference.md``; returns the files written."""
    written = []
    for fk in FILE_KINDS:
        schema_file(fk).write_text(sch.dumps(json_schema(fk)), encoding="utf-8")
        written.append(schema_file(fk))
    (docs / "file-reference.md").write_text(reference_markdown(), encoding="utf-8")
    return [*written, docs / "file-reference.md"]


def schema_command(file_kind: str | None, markdown: bool) -> int:
    """``pantocat schema``: a JSON Schema, or the file reference."""
    if markdown:
        print(reference_markdown(), end="")
        return 0
    if file_kind is None:
        raise ConfigError([Problem("command line", "KIND", f"give a file kind: {', '.join(FILE_KINDS)} (or --markdown)")])
    print(sch.dumps(json_schema(file_kind)), end="")
    return 0
