"""Assertions for tests (pytest or unittest): a walker's gait, or a series of section states, is
periodic (and stable), or AssertionError says why, with the verdict's reasons as `pdw analyse
--assert-periodic` prints them."""


def assert_periodic(series_or_walker, period=None, stable=True, *, steps=80, **analyse_keywords):
    """Analyse `series_or_walker` (a pdw.Walker, walked `steps` steps, or an N x d array of section
    states) and raise AssertionError unless it is periodic, with period `period` when given, and
    stable when `stable` (stable=False asserts periodicity only).  Returns the pdw.Gait."""
    from . import analyse  # the package's: a walker, or sections as pdw analyse --data takes them
    gait = analyse(series_or_walker, steps=steps, **analyse_keywords)
    why = "; ".join(gait.verdict)
    if gait.outcome != "periodic":
        raise AssertionError("not periodic: " + why)
    if period is not None and gait.period != period:
        raise AssertionError(f"period {gait.period}, expected {period}: " + why)
    if stable and not gait.periodic_and_stable:
        raise AssertionError("periodic but not stable: " + why)
    return gait
