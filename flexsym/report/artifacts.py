"""Derivations and notebooks of a source checkout, built into the report directory.

``derivations/*.py`` and ``notebooks/*.py`` live next to the package in a
checkout (they are not installed); when they are absent, or nbconvert or a TeX
engine is missing, that is said in the returned status lines, never hidden.

The executed notebooks are read offline: nbconvert's template would load
MathJax (and require.js, mermaid) from a CDN, so the math of a page opened
without network stayed raw TeX.  Here the template loads MathJax 3 from a copy
beside the pages instead (``mathjax/tex-svg-full.js``, every TeX extension
built in, SVG output: no font files), taken from the ``django-static-mathjax``
package (MathJax as package data, no Django needed; Apache-2.0, its licence
is copied along).
"""
from __future__ import annotations

import contextlib
import importlib.metadata
import importlib.util
import io
import os
import shutil
import tempfile
from collections.abc import Sequence
from pathlib import Path

__all__ = ["project_root", "derivation_scripts", "build_derivations", "build_derivation",
           "notebook_paths", "prepare_notebooks", "execute_notebooks", "execute_notebook",
           "execute_notebook_shared",
           "mathjax_source", "EXPECTED_SECONDS", "AFTER_CLAIMS", "NO_MATHJAX"]

_MATHJAX_JS = "tex-svg-full.js"

# nbconvert's lab template with every CDN script replaced: MathJax 3 from the copy in
# mathjax/ (configured as nbconvert configures MathJax 2: $…$ and \(…\) inline, $$…$$ and
# \[…\] display, environments, AMS numbering); no require.js (no widget or JavaScript
# output here) and no mermaid (no diagram output).  Blocks an older nbconvert lacks are
# ignored by Jinja.
_TEMPLATE = r"""{%- extends 'lab/index.html.j2' -%}
{%- block html_head_js_requirejs -%}{%- endblock html_head_js_requirejs -%}
{%- block html_head_js_mermaidjs -%}{%- endblock html_head_js_mermaidjs -%}
{%- block html_head_js_mathjax -%}
{%- if resources.flexsym_mathjax -%}
<script>
window.MathJax = {
  tex: {inlineMath: [['$', '$'], ['\\(', '\\)']],
        displayMath: [['$$', '$$'], ['\\[', '\\]']],
        processEscapes: true, processEnvironments: true, tags: 'ams'},
  svg: {fontCache: 'global'}
};
</script>
<script defer id="MathJax-script" src="{{ resources.flexsym_mathjax }}"></script>
{%- endif -%}
{%- endblock html_head_js_mathjax -%}
"""


def project_root() -> Path | None:
    """The checkout holding ``derivations/`` and ``notebooks/``, or None if not found."""
    root = Path(__file__).resolve().parents[2]
    return root if (root / "derivations").is_dir() and (root / "notebooks").is_dir() else None


EXPECTED_SECONDS: dict[str, float] = {
    "derivations/ch2_configurations": 4.0, "derivations/ch2_hamilton_beam": 3.0,
    "derivations/ch2_modes": 1.5, "derivations/ch3_departure_angles": 0.5,
    "derivations/ch3_exact_pde": 6.0, "derivations/ch3_numerator_an": 6.0,
    "derivations/ch4_placement": 3.0,
    "notebooks/ch2_beam_model": 15.0, "notebooks/ch2_spillover": 3.0,
    "notebooks/ch3_leadlag": 3.0, "notebooks/ch3_minimax": 14.0,
    "notebooks/ch3_zero_loci": 12.0, "notebooks/ch4_sensor_placement": 6.0,
    "notebooks/robustness": 7.0, "notebooks/structures": 8.0,
}
"""Expected seconds of each derivation and notebook on the 2-core machine (2026-12-15, second
session: a derivation after the claims of :data:`AFTER_CLAIMS`, a notebook in a worker's
shared kernel).

Used only to order the work of ``flexsym reproduce`` (costliest first); an entry not
listed counts 10 s.
"""


AFTER_CLAIMS: dict[str, tuple[str, ...]] = {
    "derivations/ch2_hamilton_beam": ("ch2.hamilton.pde", "ch2.hamilton.bc"),
    "derivations/ch2_modes": ("ch2.eq2.17", "ch2.eq2.20"),
    "derivations/ch3_departure_angles": ("ch3.thm3.3.departure",),
    "derivations/ch3_exact_pde": ("ch3.exact.poles", "ch3.exact.convergence", "ch3.exact.nmp"),
    "derivations/ch3_numerator_an": ("ch3.eq3.8",),
    "derivations/ch4_placement": ("ch4.thm4.2",),
}
"""Claims whose derivations a script repeats (``after`` of :class:`flexsym.claims.Job`).

``flexsym reproduce`` runs the script in the same worker, after them, where the
derivations they cached (``derive_modes``, ``derive_model_matrices``,
``derive_exact_transfer_function``, the symbolic a_n, the Hamilton derivation and its
comparison with the print, the departure angles, Theorem 4.2 and its comparison) are already there: the script's checks run on the same objects.
Measured on the 2-core machine (a warm worker, 2026-12-15): ch3_exact_pde 10.4 → 5.7 s,
ch3_numerator_an 8.3 → 5.5 s, ch2_modes 4.3 → 1.4 s, ch2_hamilton_beam 4.0 → 2.8 s,
ch3_departure_angles 0.8 → 0.0 s.
"""


def derivation_scripts() -> list[Path] | None:
    """The ``derivations/ch*.py`` scripts of the checkout, sorted; None without a checkout."""
    root = project_root()
    return None if root is None else sorted((root / "derivations").glob("ch*.py"))


def build_derivation(script: Path, out_dir: Path) -> str:
    """Run one derivation script into ``out_dir`` (.tex, and .pdf with a TeX engine).

    Parameters
    ----------
    script : pathlib.Path
        A ``derivations/ch*.py`` script (its ``main(["--out", out_dir])`` is called).
    out_dir : pathlib.Path
        Where the .tex (and .pdf) go; created if needed.

    Returns
    -------
    str
        The status line, ``"<stem>: all checks pass"`` (plus the reason when no PDF was
        made), ``"<stem>: A CHECK FAILED"`` or ``"<stem>: ERROR <exception>"``.
    """
    script, out_dir = Path(script), Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    spec = importlib.util.spec_from_file_location(f"_derivation_{script.stem}", script)
    mod = importlib.util.module_from_spec(spec)
    buf = io.StringIO()
    try:
        with contextlib.redirect_stdout(buf), contextlib.redirect_stderr(buf):
            spec.loader.exec_module(mod)
            rc = mod.main(["--out", str(out_dir)])
    except Exception as exc:  # reported, never aborts the report
        return f"{script.stem}: ERROR {type(exc).__name__}: {exc}"
    for junk in ("aux", "fls", "fdb_latexmk"):  # latexmk's bookkeeping, not part of the report
        (out_dir / f"{script.stem}.{junk}").unlink(missing_ok=True)
    pdf = (out_dir / f"{script.stem}.pdf").is_file()
    note = "" if pdf else " (no PDF: " + (buf.getvalue().strip().splitlines() or ["?"])[-1] + ")"
    return f"{script.stem}: {'all checks pass' if rc == 0 else 'A CHECK FAILED'}{note}"


def build_derivations(out_dir: Path) -> list[str]:
    """Run every ``derivations/ch*.py`` into ``out_dir`` (.tex, and .pdf with a TeX engine)."""
    scripts = derivation_scripts()
    if scripts is None:
        return ["derivations: not found (flexsym is not run from a source checkout)"]
    Path(out_dir).mkdir(parents=True, exist_ok=True)
    return [build_derivation(script, out_dir) for script in scripts]


def mathjax_source() -> Path | None:
    """The packaged MathJax 3 script (``es5/tex-svg-full.js``), or None if not installed.

    Returns
    -------
    pathlib.Path or None
        The file inside the ``mathjax`` package of ``django-static-mathjax``.
    """
    spec = importlib.util.find_spec("mathjax")
    if spec is None or not spec.submodule_search_locations:
        return None
    for loc in spec.submodule_search_locations:
        path = Path(loc) / "static" / "mathjax" / "es5" / _MATHJAX_JS
        if path.is_file():
            return path
    return None


def _copy_mathjax(out_dir: Path) -> str | None:
    """Copy MathJax (and its licence) into ``out_dir/mathjax``; its relative URL, or None."""
    src = mathjax_source()
    if src is None:
        return None
    dest = out_dir / "mathjax"
    dest.mkdir(exist_ok=True)
    shutil.copyfile(src, dest / _MATHJAX_JS)
    try:
        dist = importlib.metadata.distribution("django-static-mathjax")
        lic = next((f for f in dist.files or () if f.name.upper().startswith("LICENSE")), None)
        if lic is not None:
            shutil.copyfile(dist.locate_file(lic), dest / "LICENSE")
    except importlib.metadata.PackageNotFoundError:
        pass
    return f"mathjax/{_MATHJAX_JS}"


def _html_exporter():
    import jinja2
    from nbconvert import HTMLExporter

    return HTMLExporter(extra_loaders=[jinja2.DictLoader({"flexsym_offline.html.j2": _TEMPLATE})],
                        template_file="flexsym_offline.html.j2")


def prepare_notebooks(out_dir: Path) -> tuple[str | None, str | None]:
    """Check that notebooks can be executed and copy MathJax into ``out_dir``.

    Returns
    -------
    tuple
        ``(error, mathjax_url)``: a status line if nothing can be executed (a missing
        package), else None; the relative URL of the MathJax copy, or None when
        ``django-static-mathjax`` is missing (the math then stays TeX source).
    """
    try:
        import jupytext  # noqa: F401
        import nbformat  # noqa: F401
        from jupyter_client import KernelManager  # noqa: F401
        from nbclient import NotebookClient  # noqa: F401
        _html_exporter()
    except ImportError as exc:
        return (f"notebooks: not executed ({exc.name} is not installed; "
                "pip install 'flexsym[notebooks]')"), None
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    return None, _copy_mathjax(out_dir)


NO_MATHJAX = ("notebooks: math shown as TeX source (no MathJax to typeset it offline; "
              "pip install 'flexsym[notebooks]')")


_KERNEL_STATE = """
import sys as _s
_s.modules["flexsym._kernel_state"] = _st = type(_s)("flexsym._kernel_state")
import copy, os, warnings
import matplotlib, mpmath, numpy, flint
_st.saved = dict(cwd=os.getcwd(), path=list(_s.path), filters=list(warnings.filters),
                 rc=copy.deepcopy(dict(matplotlib.rcParams)), mp=mpmath.mp.prec,
                 err=numpy.geterr(), flint=flint.ctx.prec,
                 main={k: v for k, v in vars(_s.modules["__main__"]).items()
                       if k.startswith("__") and k.endswith("__")})
del _s, _st, copy, os, warnings, matplotlib, mpmath, numpy, flint
"""

_KERNEL_RESET = """
get_ipython().run_line_magic("reset", "-f")
import sys as _s
_st = _s.modules["flexsym._kernel_state"].saved
import os, warnings
import matplotlib, matplotlib.pyplot, mpmath, numpy, flint
matplotlib.pyplot.close("all")
os.chdir(_st["cwd"])
_s.path[:] = _st["path"]
warnings.filters[:] = _st["filters"]
matplotlib.rcParams.update(_st["rc"])
mpmath.mp.prec = _st["mp"]
numpy.seterr(**_st["err"])
flint.ctx.prec = _st["flint"]
get_ipython().execution_count = 1
del os, warnings, matplotlib, mpmath, numpy, flint
for _k, _v in _st["main"].items():   # __spec__ & co., which %reset drops (multiprocessing needs it)
    setattr(_s.modules["__main__"], _k, _v)
del _s, _st, _k, _v
"""

_SHARED: dict = {}


def _shutdown_shared_kernel() -> None:
    km = _SHARED.pop("km", None)
    if km is not None and km.has_kernel:
        km.shutdown_kernel(now=True)
    sock = _SHARED.pop("sock", None)
    if sock is not None:
        shutil.rmtree(sock, ignore_errors=True)


def _run_silently(km, code: str, timeout: float = 120) -> None:
    """Run ``code`` in the kernel without recording it (store_history=False); raise on error."""
    kc = km.client()
    kc.start_channels()
    try:
        kc.wait_for_ready(timeout=timeout)
        reply = kc.execute_interactive(code, store_history=False, timeout=timeout,
                                       output_hook=lambda msg: None)
    finally:
        kc.stop_channels()
    if reply["content"]["status"] != "ok":
        raise RuntimeError(f"kernel reset failed: {reply['content'].get('ename')}")


def _shared_kernel(path: Path):
    """This process's kernel for notebooks, reset to the state it started in.

    Started once per process (cwd: the notebook's directory) and shut down at exit;
    before each notebook its user namespace is cleared (``%reset -f``), figures
    closed and what a notebook may change process-wide (working directory,
    ``sys.path``, warning filters, matplotlib's rcParams, mpmath's, NumPy's and
    python-flint's numeric settings, the execution counter) restored.  Imported modules
    (and their caches of pure results) stay: that is the time saved.
    """
    from jupyter_client import KernelManager

    km = _SHARED.get("km")
    if km is None or not km.is_alive() or _SHARED.get("cwd") != str(path.parent):
        _shutdown_shared_kernel()
        sock = tempfile.mkdtemp(prefix="flexsym-kernel-")
        km = KernelManager(kernel_name="python3", transport="ipc", ip=os.path.join(sock, "k"))
        # no history database: the execution counter restarts at 1 for every notebook
        km.start_kernel(cwd=str(path.parent), extra_arguments=["--HistoryManager.enabled=False"])
        _SHARED.update(km=km, sock=sock, cwd=str(path.parent))
        if not _SHARED.get("atexit"):
            import atexit
            import multiprocessing.util

            atexit.register(_shutdown_shared_kernel)
            # a pool worker leaves by os._exit, after multiprocessing's finalizers only
            multiprocessing.util.Finalize(None, _shutdown_shared_kernel, exitpriority=10)
            _SHARED["atexit"] = True
        _run_silently(km, _KERNEL_STATE)
    else:
        _run_silently(km, _KERNEL_RESET)
    return km


@contextlib.contextmanager
def _fresh_kernel():
    """A kernel manager of a new kernel (started by the client), shut down afterwards."""
    from jupyter_client import KernelManager

    with tempfile.TemporaryDirectory(prefix="flexsym-kernel-") as sock:
        # local IPC sockets: nothing listens on TCP (and ipykernel has no warning to print)
        km = KernelManager(kernel_name="python3", transport="ipc", ip=os.path.join(sock, "k"))
        try:
            yield km
        finally:  # the client does not own km, so it leaves the kernel running
            if km.has_kernel:
                km.shutdown_kernel(now=True)


@contextlib.contextmanager
def _reused_kernel(path: Path):
    """The shared kernel (:func:`_shared_kernel`), shut down if the notebook fails or hangs (the
    next one then starts afresh)."""
    try:
        yield _shared_kernel(path)
    except Exception:
        _shutdown_shared_kernel()
        raise


def execute_notebook(path: Path, out_dir: Path, mathjax_url: str | None,
                     timeout: int = 900, *, reuse_kernel: bool = False) -> str:
    """Execute one notebook with a real kernel and save it as ``out_dir/<name>.html``.

    Parameters
    ----------
    path : pathlib.Path
        A Jupytext percent-format notebook.
    out_dir : pathlib.Path
        Where the HTML page goes (see :func:`prepare_notebooks` for MathJax).
    mathjax_url : str or None
        URL of MathJax relative to the page, from :func:`prepare_notebooks`.
    timeout : int
        Seconds allowed per cell.
    reuse_kernel : bool
        Run in this process's shared kernel (``_shared_kernel``), reset
        between notebooks, instead of a new kernel: saves the kernel's start and the
        notebook's imports (~3 s a notebook on the 2-core machine).  The test suite
        executes every notebook in a kernel of its own.

    Returns
    -------
    str
        ``"<name>: executed"`` or ``"<name>: FAILED: <error>"`` (the partially
        executed notebook is written all the same).
    """
    import jupytext
    import nbformat
    from nbclient import NotebookClient

    path, out_dir = Path(path), Path(out_dir)
    nb = jupytext.read(path)
    try:
        with (_reused_kernel(path) if reuse_kernel else _fresh_kernel()) as km:
            NotebookClient(nb, km=km, timeout=timeout,
                           resources={"metadata": {"path": str(path.parent)}}).execute()
        status = "executed"
    except Exception as exc:  # the partially executed notebook is still written
        status = f"FAILED: {type(exc).__name__}"
    body, _ = _html_exporter().from_notebook_node(nbformat.from_dict(nb),
                                                  resources={"flexsym_mathjax": mathjax_url})
    (out_dir / f"{path.stem}.html").write_text(body, encoding="utf-8")
    return f"{path.stem}: {status}"


def execute_notebook_shared(path: Path, out_dir: Path, mathjax_url: str | None) -> str:
    """:func:`execute_notebook` in this process's shared kernel (``reuse_kernel=True``).

    What ``flexsym reproduce`` runs in its worker processes (a module-level function,
    so that the pool can send it by name).
    """
    return execute_notebook(path, out_dir, mathjax_url, reuse_kernel=True)


def notebook_paths() -> list[Path] | None:
    """The ``notebooks/*.py`` of the checkout, sorted; None without a checkout."""
    root = project_root()
    return None if root is None else sorted((root / "notebooks").glob("*.py"))


def execute_notebooks(out_dir: Path, timeout: int = 900,
                      paths: Sequence[Path] | None = None) -> list[str]:
    """Execute notebooks with a real kernel and save each as HTML in ``out_dir``.

    Parameters
    ----------
    out_dir : pathlib.Path
        Where ``<name>.html`` and the MathJax copy (``mathjax/``) are written.
    timeout : int
        Seconds allowed per cell.
    paths : sequence of pathlib.Path, optional
        Jupytext percent-format notebooks to run; by default every
        ``notebooks/*.py`` of the checkout.

    Returns
    -------
    list of str
        One status line per notebook (``"<name>: executed"`` or
        ``"<name>: FAILED: <error>"``), plus a line if the math cannot be typeset
        offline (``django-static-mathjax`` missing).
    """
    if paths is None:
        paths = notebook_paths()
        if paths is None:
            return ["notebooks: not found (flexsym is not run from a source checkout)"]
    error, mathjax_url = prepare_notebooks(out_dir)
    if error is not None:
        return [error]
    lines = [execute_notebook(path, out_dir, mathjax_url, timeout) for path in map(Path, paths)]
    if mathjax_url is None:
        lines.append(NO_MATHJAX)
    return lines
