"""Progress bars (tqdm) for the command line's long runs, drawn on stderr only when it is a
terminal (tqdm's ``disable=None``), so that notebooks, pipes and logs stay clean."""

from contextlib import contextmanager

from tqdm import tqdm


@contextmanager
def time_bar(enabled, t_end, description):
    """A bar over simulated time [0, ``t_end``] s: yields a function ``reached(t)`` to call as
    the run reaches time t (a no-op if not ``enabled`` or stderr is not a terminal)."""
    if not enabled:
        yield lambda _t: None
        return
    with tqdm(total=float(t_end), desc=description, unit="s", disable=None, leave=False,
              bar_format="{desc}: {percentage:3.0f}%|{bar}| t = {n:.4g} of {total:.4g} s "
                         "[{elapsed}<{remaining}]") as bar:

        def reached(t):
            bar.update(max(0.0, min(float(t), bar.total) - bar.n))

        yield reached


def items_bar(enabled, items, description):
    """``items`` wrapped in a bar counting them (plain ``items`` if not ``enabled``)."""
    if not enabled:
        return items
    return tqdm(items, desc=description, disable=None, leave=False)


@contextmanager
def count_bar(enabled, total, description):
    """A bar counting up to ``total`` items: yields a function ``advance(k)`` to call as k more
    are done (a no-op if not ``enabled`` or stderr is not a terminal)."""
    if not enabled:
        yield lambda _k=1: None
        return
    with tqdm(total=total, desc=description, disable=None, leave=False) as bar:
        yield bar.update
