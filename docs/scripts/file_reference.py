"""Write docs/file-reference.md and the JSON Schemas in pantocat/schemas/ from the readers
(pantocat/studies/formats.py). Run after changing a reader, an example or a meaning:

    python docs/scripts/file_reference.py
"""
from __future__ import annotations

from pathlib import Path

from pantocat.studies.formats import write_all

if __name__ == "__main__":
    for path in write_all(Path(__file__).resolve().parents[1]):
        print(f"wrote {path}")
