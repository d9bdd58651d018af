"""Wall time of ``pantocat check`` on every shipped file, one process per file as a user runs it:
cold (an empty cache folder: pint imported and its registry built, frame solids computed) and warm
(after one check of every file has filled the cache folder).

    python benchmarks/check_times.py
"""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FILES = sorted([*(ROOT / "models").glob("*/*.yaml"), *(ROOT / "studies").glob("*.yaml")])


def check(files: list[Path], cache: Path) -> float:
    env = {**os.environ, "PYTHONPATH": str(ROOT), "PANTOCAT_CACHE": str(cache)}
    t0 = time.perf_counter()
    done = subprocess.run([sys.executable, "-m", "pantocat", "check", *map(str, files)], env=env,
                          capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(done.stdout + done.stderr)
    return time.perf_counter() - t0


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as tmp:
        warm = Path(tmp) / "warm"
        check(FILES, warm)
        rows = []
        for i, f in enumerate(FILES):
            rows.append((check([f], Path(tmp) / f"cold{i}"), check([f], warm), f.relative_to(ROOT)))
    for cold, w, f in rows:
        print(f"{cold:6.2f} s cold {w:6.2f} s warm  {f}")
    print(f"{len(rows)} files: warm mean {sum(r[1] for r in rows) / len(rows):.2f} s, max {max(r[1] for r in rows):.2f} s; "
          f"cold mean {sum(r[0] for r in rows) / len(rows):.2f} s, max {max(r[0] for r in rows):.2f} s; "
          f"load average {os.getloadavg()[0]:.1f}")
