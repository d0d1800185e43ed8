"""The data files of the benchmarks (stdlib only, so that a driver without VTK can use it):
Data/, and a plain copy of a .bz2 file, made once into CACHE (the readers read plain text only)."""

import bz2
import os
import shutil
import tempfile

DATA = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                                     "Data"))
DEFAULT_GRO = os.path.join(DATA, "bigbox.gro.bz2")
CACHE = os.path.join(tempfile.gettempdir(), "particleao-benchmarks")


def PlainFile(path):
    """path itself, or for a .bz2 its decompressed copy in CACHE (made when missing or older)."""
    if not path.endswith(".bz2"):
        return path
    plain = os.path.join(CACHE, os.path.basename(path)[:-4])
    if not os.path.exists(plain) or os.path.getmtime(plain) < os.path.getmtime(path):
        os.makedirs(CACHE, exist_ok=True)
        partial = plain + ".part%d" % os.getpid()
        with bz2.open(path, "rb") as src, open(partial, "wb") as dst:
            shutil.copyfileobj(src, dst)
        os.replace(partial, plain)
    return plain
