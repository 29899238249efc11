"""The build step pyproject.toml's metadata cannot say: the shared objects.

`pip install .` runs build_py, which here also writes the self-describing C source of the
library (python/gen_ffi.py over headers.txt's headers) and compiles it twice with the system's C
compiler ($CC, else cc): walkmech/libwalkmech.so (double) and walkmech/libwalkmech_float.so
(float), the same objects `make shared` builds into build/.
"""
import os
import shlex
import subprocess
import sys
import tempfile

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = os.path.dirname(os.path.abspath(__file__))


class BuildWithLibrary(build_py):
    def run(self):
        build_py.run(self)
        headers = open(os.path.join(HERE, "headers.txt")).read().split()
        out_dir = os.path.join(self.build_lib, "walkmech")
        os.makedirs(out_dir, exist_ok=True)
        cc = shlex.split(os.environ.get("CC", "cc"))
        with tempfile.TemporaryDirectory() as tmp:
            src = os.path.join(tmp, "walkmech_ffi.c")
            subprocess.check_call([sys.executable, os.path.join(HERE, "python", "gen_ffi.py"), src]
                                  + [os.path.join(HERE, h) for h in headers], cwd=HERE)
            for name, flags in (("libwalkmech.so", []), ("libwalkmech_float.so", ["-DWM_FLOAT"])):
                subprocess.check_call(cc + ["-std=c99", "-O2", "-fPIC", "-shared", "-fvisibility=hidden"]
                                      + flags + ["-I", HERE, src, "-o", os.path.join(out_dir, name), "-lm"])


setup(cmdclass={"build_py": BuildWithLibrary})
