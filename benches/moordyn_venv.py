"""The Python environment of the MoorDyn comparison scripts (compare_moordyn.py and the
reference generators reference_moordyn_*.py): ``target/moordyn-venv`` under the repository root
with ``moordyn==2.7.2`` and ``numpy``, created on first use, and the calling script re-executed
inside it with the same arguments. Standard library only, so it runs before the environment
exists. MoorDyn is a comparison peer, never a dependency of the crate."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parent.parent
VENV = REPO / "target" / "moordyn-venv"
MOORDYN_VERSION = "2.7.2"
_REEXEC = "VFMOOR_MOORDYN_REEXEC"


def venv_python() -> Path:
    return VENV / ("Scripts/python.exe" if os.name == "nt" else "bin/python")


def in_venv() -> bool:
    try:
        return Path(sys.prefix).resolve() == VENV.resolve()
    except OSError:
        return False


def ensure_venv_and_reexec(script: Path, argv) -> None:
    """Create target/moordyn-venv with moordyn==2.7.2 + numpy and re-exec `script` inside it."""
    if in_venv():
        return
    if os.environ.get(_REEXEC) == "1":
        sys.exit(f"error: re-executed but sys.prefix={sys.prefix!r} is not {VENV}")
    py = venv_python()
    if not py.exists():
        print(f"[setup] creating virtual environment {VENV}", file=sys.stderr)
        VENV.parent.mkdir(parents=True, exist_ok=True)
        subprocess.run([sys.executable, "-m", "venv", str(VENV)], check=True)
    probe = ("import importlib.metadata as m, numpy, moordyn; "
             f"raise SystemExit(0 if m.version('moordyn') == '{MOORDYN_VERSION}' else 1)")
    ok = subprocess.run([str(py), "-c", probe], stdout=subprocess.DEVNULL,
                        stderr=subprocess.DEVNULL).returncode == 0
    if not ok:
        print(f"[setup] pip install moordyn=={MOORDYN_VERSION} numpy into {VENV}", file=sys.stderr)
        subprocess.run([str(py), "-m", "pip", "install", "--quiet", "--disable-pip-version-check",
                        f"moordyn=={MOORDYN_VERSION}", "numpy"], check=True)
    env = dict(os.environ, **{_REEXEC: "1"})
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(str(py), [str(py), str(script), *argv], env)
