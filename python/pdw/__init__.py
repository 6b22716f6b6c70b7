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

from . import _pdw
from ._pdw import Gait, Simulation, StrideMap, Walker, analyse, basin, certify, evolve, simulate, stride_map, sweep, has_render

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
