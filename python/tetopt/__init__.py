"""tetopt: tetrahedral (and hexahedral) mesh improvement.

    import tetopt
    m = tetopt.read("part.mesh")               # any format the CLI reads
    report = tetopt.improve(m, swap="insphere,minmax", smooth="opt:maxmin-sine", passes=6)
    tetopt.write(m, "out.vtu")

Meshes are validated as files are: a bad array or file raises tetopt.Error,
a ValueError, with the CLI's one-line message. Array properties (points,
tets, ...) return new arrays. `improve` runs the CLI's own code, so its mesh
and report are the CLI's, bit for bit.
"""
import json as _json

from . import _tetopt
from ._tetopt import Error, HexMesh, Mesh, generate, quality, read, write
from . import minimax
from ._meshio import from_meshio, to_meshio

__all__ = ["Error", "Mesh", "HexMesh", "generate", "read", "write", "quality", "improve", "improve_options",
           "from_meshio", "to_meshio", "minimax"]


def _option_table():
    return {name: (is_flag, default, help) for name, is_flag, default, help in _tetopt._improve_options()}


_OPTIONS = _option_table()


def improve_options():
    """{keyword: (is_flag, default, help)} of every option improve takes (the CLI's, '-' as '_')."""
    return {name.replace("-", "_"): spec for name, spec in _OPTIONS.items()}


def _flags(options):
    flags = []
    for key, value in options.items():
        name = key.replace("_", "-")
        if name not in _OPTIONS:
            raise TypeError(f"improve() got an unexpected keyword argument '{key}'")
        if value is None:
            continue
        is_flag = _OPTIONS[name][0]
        if is_flag:
            if not isinstance(value, bool):
                raise TypeError(f"improve(): {key} is a switch and takes True or False, got {value!r}")
            if value:
                flags.append("--" + name)
            continue
        if isinstance(value, bool):
            raise TypeError(f"improve(): {key} takes a value, not {value!r}")
        if isinstance(value, (list, tuple)):
            value = ",".join(str(v) for v in value)
        elif isinstance(value, float):
            value = repr(value)
        elif not isinstance(value, str):
            value = str(value.item() if hasattr(value, "item") else value)
        flags += ["--" + name, value]
    return flags


def improve(mesh, *, verbose=False, **options):
    """Improves mesh (a Mesh or a HexMesh) in place, as `tetopt improve` does.

    Every option of `tetopt improve` is a keyword argument, '-' written '_':
    swap="insphere,minmax", smooth="opt:maxmin-sine", passes=6, cycles=1,
    threads=0, preset="aggressive", boundary="slide", freeze_boundary=True,
    time_limit=10.0, ... (improve_options() lists them all with their help).
    Switches take True or False. verbose=True prints the CLI's progress lines
    to stderr.

    Returns the CLI's JSON report as a dict. The GIL is released while the
    mesh is improved. Ctrl-C stops the run at its next safe point and raises
    KeyboardInterrupt; the mesh is left as it was, or with on_interrupt="save"
    holds the mesh improved so far. A bad option raises ValueError (TypeError
    for an unknown keyword) and leaves the mesh untouched.
    """
    if not isinstance(mesh, (Mesh, HexMesh)):
        raise TypeError(f"improve() needs a tetopt.Mesh or tetopt.HexMesh, got {type(mesh).__name__}")
    report, interrupted = _tetopt._improve(mesh, _flags(options), bool(verbose))
    if interrupted:
        raise KeyboardInterrupt("tetopt.improve interrupted")
    return _json.loads(report)


def _option_doc():
    lines = [f"    {name.replace('-', '_')}{'' if flag else '=' + (default or '...')}: {help}"
             for name, (flag, default, help) in sorted(_OPTIONS.items())]
    return "\n\n    Options:\n" + "\n".join(lines) + "\n"


improve.__doc__ += _option_doc()
Mesh.to_meshio = to_meshio
HexMesh.to_meshio = to_meshio
