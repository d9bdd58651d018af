"""The package build compiles the fast solver's step into numba's cache, which the wheel carries
(``pantocat/solver/fast/precompile.py``): the first ``pantocat run`` after ``pip install`` loads it
instead of compiling. Everything else is in pyproject.toml."""
import os
import subprocess
import sys

from setuptools import setup
from setuptools.command.build_py import build_py


class BuildWithKernels(build_py):
    """build_py, then the compiled step into the build tree's ``__pycache__`` folders."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):  # the sources' own __pycache__ fills on the first run
            return
        env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
        env["PYTHONPATH"] = os.path.abspath(self.build_lib)
        # a failure only costs the first run its compile (said on stderr then): the build goes on
        done = subprocess.run([sys.executable, "-m", "pantocat.solver.fast.precompile"], env=env,
                              cwd=self.build_lib, check=False)
        if done.returncode != 0:
            print("pantocat: the fast solver's step was not precompiled; its first run compiles it",
                  file=sys.stderr)


setup(cmdclass={"build_py": BuildWithKernels})
