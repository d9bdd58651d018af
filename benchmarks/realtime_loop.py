"""The real-time loop's figures (docs/realtime.md), measured as a user runs them: ``pantocat rig-sim``
in its own process, ``pantocat realtime`` against it over UDP (or ``--transport shm``) on this machine.

    python benchmarks/realtime_loop.py latency [--seconds 60] [--bridge-steps N]   # 1 kHz for 60 s
    python benchmarks/realtime_loop.py accuracy                 # the EN 50318 run against its offline run
    python benchmarks/realtime_loop.py lockstep                 # the same, the rig answering in lockstep

``latency`` runs the EN 50318 line at 35 km/h (60 s stay on the 600 m line; the step's cost does not
depend on the speed). ``accuracy`` runs studies/realtime-en50318-300kmh.yaml offline (``pantocat
run``) and in the loop: zero delay (force- and displacement-driven), a 2 ms actuator delay without
and with its compensation; it prints mean, sigma and the RMS of the difference of the 20 Hz filtered
forces in the analysis section against the offline run. Each loop prints its realtime.json summary
and the machine's load average (a loop on a loaded machine bridges and overruns: say the load with
the figures). ``lockstep`` runs the same cases in this process, the rig answering each message
before the next slot (no clock: the loop's numerics alone, as tests/realtime/test_loop_figures.py).
"""
from __future__ import annotations

import argparse
import csv
import json
import os
import socket
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
STUDY = ROOT / "studies" / "realtime-en50318-300kmh.yaml"
ENV = {**os.environ, "PYTHONPATH": str(ROOT), "MPLBACKEND": "Agg", "EXUDYN_SUPPRESS_UI_WINDOW_OPEN": "1"}


def _port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _pantocat(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pantocat", *args], env=ENV, capture_output=True, text=True)


FIFO: tuple[str, ...] = ()  # ("--fifo-priority", "N") for both processes, from --fifo
TRANSPORT = ["udp"]          # or shm, from --transport


def loop(sim: Path, out: Path, rig_args: tuple[str, ...] = ()) -> dict:
    """One loop against a fresh rig-sim; its realtime.json."""
    address = f"udp://127.0.0.1:{_port()}" if TRANSPORT[0] == "udp" else f"shm://pantocat-bench-{_port()}"
    rig = subprocess.Popen([sys.executable, "-m", "pantocat", "rig-sim", "en50318-2mass", "--connect", address,
                            "--idle-timeout", "120", *rig_args, *FIFO], env=ENV, stderr=subprocess.PIPE, text=True)
    try:
        done = _pantocat("realtime", str(sim), "--rig", address, "--out", str(out), *FIFO)
        rig.wait(timeout=120)
    finally:
        rig.kill()
    if done.returncode not in (0, 1):
        sys.exit(done.stdout + done.stderr)
    return json.loads((out / "realtime.json").read_text())


def variant(tmp: Path, name: str, changes: dict) -> Path:
    """The study file with its top-level keys (and realtime keys) changed."""
    import yaml

    data = yaml.safe_load(STUDY.read_text())
    data["catenary"] = str((STUDY.parent / data["catenary"]).resolve())
    for p in data["pantographs"]:
        p["model"] = str((STUDY.parent / p["model"]).resolve())
    data["realtime"] = {**data["realtime"], "connect_timeout": "60 s", **changes.pop("realtime", {})}
    data.update(changes)
    path = tmp / f"{name}.yaml"
    path.write_text(yaml.safe_dump(data), encoding="utf-8")
    return path


def _line(name: str, rt: dict) -> str:
    lat = rt["latency"]
    return (f"{name:28s} {rt['steps_done']:6d}/{rt['steps']:<6d} {rt['measured_rate_Hz']:8.1f} Hz  latency median "
            f"{lat['median_ms']:.3f} p99 {lat['p99_ms']:.3f} p99.9 {lat['p99_9_ms']:.3f} max {lat['max_ms']:.3f} ms  "
            f"overruns {rt['overruns']} ({rt['overrun_pct']:.3f} %) bridged {rt['bridged_steps']} late "
            f"{rt['late_messages']} lost {rt['lost_messages']}  load {rt['load_average'][0]:.1f}")


def latency(seconds: float, bridge: int | None) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        sim = variant(Path(tmp), "latency", {"realtime": {} if bridge is None else {"bridge_steps": bridge},
                                             "speed": "35 km/h", "duration": f"{seconds} s",
                                             "analysis": {"section": [f"{10 + 1.9 * seconds} m", f"{10 + 7.7 * seconds} m"]},
                                             "outputs": {"files": "statistics"}})
        rt = loop(sim, Path(tmp) / "out", ("--noise", "1"))
    print(_line(f"{seconds:g} s at 1 kHz", rt))


def _filtered(folder: Path) -> tuple[np.ndarray, np.ndarray]:
    with open(folder / "timeseries.csv") as f:
        rows = list(csv.DictReader(f))
    return (np.array([float(r["pantograph_position_m"]) for r in rows]),
            np.array([float(r["pantograph_force_filtered_N"]) for r in rows]))


def accuracy() -> None:
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        off = tmp / "offline"
        done = _pantocat("run", str(STUDY), "--out", str(off))
        if done.returncode:
            sys.exit(done.stdout + done.stderr)
        base = json.loads((off / "summary.json").read_text())
        x, f0 = _filtered(off)
        lo, hi = base["analysis_section_m"]
        sec = (x >= lo) & (x <= hi)
        stats = base["pantographs"][0]["stats"]
        print(f"{'offline (pantocat run)':28s} mean {stats['mean_N']:.2f} N sigma {stats['std_N']:.2f} N")
        cases = [("zero delay, force", {}, ()),
                 ("zero delay, displacement", {"drive": "displacement"}, ("--drive", "displacement")),
                 ("2 ms delay, uncompensated", {}, ("--delay-ms", "2")),
                 ("2 ms delay, compensated", {"compensation": "2 ms"}, ("--delay-ms", "2"))]
        for name, rt_changes, rig_args in cases:
            out = tmp / name.replace(" ", "_").replace(",", "")
            rt = loop(variant(tmp, out.name, {"realtime": rt_changes}), out, rig_args)
            s = json.loads((out / "summary.json").read_text())["pantographs"][0]["stats"]
            rms = float(np.sqrt(np.mean((_filtered(out)[1][sec] - f0[sec]) ** 2)))
            print(f"{name:28s} mean {s['mean_N']:.2f} N ({100 * (s['mean_N'] / stats['mean_N'] - 1):+.2f} %) sigma "
                  f"{s['std_N']:.2f} N ({100 * (s['std_N'] / stats['std_N'] - 1):+.2f} %) RMS difference {rms:.2f} N")
            print("    " + _line("", rt))


def lockstep_cases() -> None:
    from dataclasses import replace

    sys.path.insert(0, str(ROOT))
    from pantocat.config.simulation import load_simulation
    from pantocat.post.statistics import in_section, lowpass
    from pantocat.post.summary import summarize
    from pantocat.realtime.commands import run_result
    from pantocat.realtime.model import loop_config
    from pantocat.solver.registry import simulate
    from tests.realtime.conftest import lockstep

    study = load_simulation(STUDY)
    off = simulate(study)
    want = summarize(off)["pantographs"][0]["stats"]
    sel = in_section(off.positions["pantograph"], study.section())
    f0 = lowpass(off.strips[0].force, 1e-3)
    print(f"{'offline (fast solver)':28s} mean {want['mean_N']:.2f} N sigma {want['std_N']:.2f} N")
    for name, delay, changes in (("zero delay, force", 0.0, {}), ("zero delay, displacement", 0.0, {"drive": "displacement"}),
                                 ("2 ms delay, uncompensated", 0.002, {}),
                                 ("2 ms delay, compensated", 0.002, {"compensation": 0.002}),
                                 ("2 ms, displacement, comp.", 0.002, {"drive": "displacement", "compensation": 0.002})):
        cfg = replace(study, realtime=replace(loop_config(study).realtime, **changes))
        cat, loop_, _ = lockstep(cfg, delay)
        r = run_result(cat, loop_.out, np.zeros(1))
        s = summarize(r)["pantographs"][0]["stats"]
        rms = float(np.sqrt(np.mean((lowpass(r.strips[0].force, 1e-3)[sel] - f0[sel]) ** 2)))
        print(f"{name:28s} mean {s['mean_N']:.2f} N ({100 * (s['mean_N'] / want['mean_N'] - 1):+.2f} %) sigma "
              f"{s['std_N']:.2f} N ({100 * (s['std_N'] / want['std_N'] - 1):+.2f} %) RMS difference {rms:.2f} N")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=("latency", "accuracy", "lockstep"))
    ap.add_argument("--seconds", type=float, default=60.0)
    ap.add_argument("--bridge-steps", type=int, help="latency: bridge this many missing messages (default: the file's 5)")
    ap.add_argument("--fifo", type=int, metavar="N", help="both processes under the FIFO scheduler at priority N")
    ap.add_argument("--transport", choices=("udp", "shm"), default="udp")
    args = ap.parse_args()
    TRANSPORT[0] = args.transport
    FIFO = ("--fifo-priority", str(args.fifo)) if args.fifo else ()
    {"latency": lambda: latency(args.seconds, args.bridge_steps), "accuracy": accuracy, "lockstep": lockstep_cases}[args.what]()
