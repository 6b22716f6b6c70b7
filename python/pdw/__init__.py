"""pdw from Python: passive dynamic walkers, their stride maps, gaits, sweeps and certificates.

Thin over the C++ library (docs/python.md): the same names as the C++ and the pdw command line,
the library's checks and messages.  Arrays are NumPy arrays (float64; Floquet multipliers
complex128).

    import pdw
    w = pdw.load_walker("assets/walkers/slope0.05-push.json")
    g = pdw.analyse(w, steps=150)          # g.period, g.stable, g.floquet_multipliers, g.verdict
    P = pdw.stride_map(w); P(g.fixed_point) # the stride map as a function
"""
import json as _json
import os as _os
import tempfile as _tempfile

from . import _pdw
from ._pdw import Gait, Simulation, StrideMap, Walker, basin, certify, evolve, simulate, stride_map, sweep, has_render

if has_render:
    from ._pdw import frames, render, renderer_draws

from . import testing

__all__ = ["Walker", "Gait", "Simulation", "StrideMap", "load_walker", "walker", "simulate", "analyse", "stride_map",
           "sweep", "certify", "basin", "evolve", "has_render", "testing"] + (["render", "frames", "renderer_draws"] if has_render else [])


def load_walker(path, *, model="", allow_out_of_range=False):
    """The walker in a walker file (any model: docs/models.md), or one given as a dict of the file's
    keys (as pdw.walker).  `model`: a gene walker's "ode" (the ODE walker, the default) or "kneed"
    (the exact model); for another file only its own.  FileNotFoundError for a file that is not
    there, ValueError with the file's problem otherwise."""
    if isinstance(path, dict):
        return walker(path, model=model, allow_out_of_range=allow_out_of_range)
    return _pdw._load_walker(_os.fspath(path), model, allow_out_of_range)


def walker(parameters=None, /, *, model="", allow_out_of_range=False, **keys):
    """A walker from its parameters: the walker file's keys as a dict and/or keyword arguments,
    read as that file's JSON by the same parser, so a bad value gets the file's message naming the
    key, e.g. pdw.walker(model="rimless_wheel", spokes=2, ...) -> ValueError "... 'spokes' ...".
    `model` here is the walker file's "model" key when the keys have none, else as load_walker's."""
    document = dict(parameters or {})
    document.update(keys)
    open_as = model
    if model and "model" not in document and model not in ("ode", "kneed"):
        document["model"], open_as = model, ""
    source = "pdw.walker(" + ", ".join(document) + ")"
    return _pdw._parse_walker(_json.dumps(document), source, open_as, allow_out_of_range)


def analyse(walker, *, steps=80, tolerance=None, fd_step=None, newton_tolerance=None, roughness=False,
            coordinates=None, bootstrap_samples=500, seed=1):
    """The gait (pdw.Gait) of a walker's walk of `steps` steps, as `pdw analyse WALKER.json` finds
    it, or of a series of section states (an N x d array, one row per heel strike; `coordinates`
    names its columns), as `pdw analyse --data FILE` finds it for that table: the noise floor and
    tolerances from the data, the multipliers estimated (`bootstrap_samples`, `seed`)."""
    if isinstance(walker, Walker):
        return _pdw._analyse_walker(walker, steps, tolerance, fd_step, newton_tolerance, roughness)
    for keyword, value in (("fd_step", fd_step), ("newton_tolerance", newton_tolerance), ("roughness", roughness)):
        if value not in (None, False):
            raise ValueError(f"{keyword}: a series of sections has no stride map to take it (give a pdw.Walker)")
    import numpy
    try:
        sections = numpy.asarray(walker, dtype=numpy.float64)
    except (TypeError, ValueError):
        sections = None
    if sections is None or sections.ndim != 2 or sections.shape[0] < 1 or sections.shape[1] < 1:
        raise ValueError("walker: expected a pdw.Walker or the section states as an N x d array (one row per heel strike), got "
                         + repr(walker)[:200])
    names = list(coordinates) if coordinates is not None else [f"x{j}" for j in range(sections.shape[1])]
    if len(names) != sections.shape[1]:
        raise ValueError(f"coordinates: {len(names)} names for sections of dimension {sections.shape[1]}")
    # The table `pdw analyse --data` reads, each value to the digits that read back as the same double.
    with _tempfile.TemporaryDirectory(prefix="pdw-sections-") as folder:
        table = _os.path.join(folder, "sections.csv")
        numpy.savetxt(table, sections, delimiter=",", fmt="%.17g", header=",".join(names), comments="")
        try:
            return _pdw._analyse_data(table, tolerance, bootstrap_samples, seed)
        except (ValueError, RuntimeError) as e:
            raise type(e)(str(e).replace(table, "walker (the sections)")) from None
