"""Execute every ``notebooks/*.py`` (jupytext percent format) in a real Jupyter kernel.

A notebook that CI never runs rots; each one here is converted with jupytext and
run cell by cell by nbclient, and any cell error fails the test.

Kernel: nbclient asks jupyter_client for the ``python3`` kernel spec.  When
ipykernel is installed (it is in the ``test`` extra), jupyter_client always
provides that spec and launches it with ``sys.executable``, the interpreter
running pytest, so the kernel sees the editable flexsym install.  Only if the
spec is missing, or a user-level ``python3`` spec points at another
interpreter, does the session fixture write a private spec for this
interpreter into a temporary directory and put it first on ``JUPYTER_PATH``
(never touching the user's own kernel specs).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

import jupytext
import nbclient
from jupyter_client.kernelspec import KernelSpecManager, NoSuchKernel

REPO = Path(__file__).resolve().parent.parent
NOTEBOOK_DIR = REPO / "notebooks"
NOTEBOOKS = sorted(NOTEBOOK_DIR.glob("*.py"))
KERNEL = "python3"


def _spec_runs_this_interpreter() -> bool:
    """True if the ``python3`` spec exists and would launch ``sys.executable``."""
    try:
        spec = KernelSpecManager().get_kernel_spec(KERNEL)
    except NoSuchKernel:
        return False
    exe = spec.argv[0] if spec.argv else ""
    # jupyter_client substitutes sys.executable for a bare "python"/"python3"
    return exe in {"python", "python3"} or os.path.realpath(exe) == os.path.realpath(sys.executable)


@pytest.fixture(scope="session")
def python3_kernel(tmp_path_factory):
    """Name of a kernel spec that runs the current interpreter (see module docstring)."""
    if _spec_runs_this_interpreter():
        yield KERNEL
        return
    from ipykernel.kernelspec import install

    prefix = tmp_path_factory.mktemp("jupyter-prefix")
    install(kernel_name=KERNEL, prefix=str(prefix))  # argv[0] = sys.executable
    with pytest.MonkeyPatch.context() as mp:
        data_dir = prefix / "share" / "jupyter"
        mp.setenv("JUPYTER_PATH", os.pathsep.join(
            [str(data_dir)] + [p for p in os.environ.get("JUPYTER_PATH", "").split(os.pathsep) if p]))
        assert _spec_runs_this_interpreter(), "could not provide a python3 kernel spec"
        yield KERNEL


def test_notebooks_exist():
    assert NOTEBOOKS, f"no notebooks found in {NOTEBOOK_DIR}"


# slow step: the full reproduction (tests/test_claims.py::test_full_reproduce, slow) executes
# every notebook too, and fails on any cell error
@pytest.mark.slow
@pytest.mark.notebook
@pytest.mark.parametrize("path", NOTEBOOKS, ids=[p.name for p in NOTEBOOKS])
def test_notebook_executes(path: Path, python3_kernel: str):
    nb = jupytext.read(path)
    n_code = sum(cell.cell_type == "code" for cell in nb.cells)
    assert n_code > 0, f"{path.name}: no code cells (is it in jupytext percent format?)"
    client = nbclient.NotebookClient(
        nb, timeout=600, kernel_name=python3_kernel,
        resources={"metadata": {"path": str(NOTEBOOK_DIR)}},
    )
    client.execute()  # raises CellExecutionError on the first failing cell
    errors = [out for cell in nb.cells if cell.cell_type == "code"
              for out in cell.get("outputs", []) if out.get("output_type") == "error"]
    assert not errors, f"{path.name}: error outputs {[e.get('ename') for e in errors]}"
