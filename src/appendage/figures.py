"""Figs. 2-5 of the paper regenerated from a ``Comparison``, the book's other views of them, and
the formatting of numbers for the book's prose.

Every figure uses the Okabe-Ito palette (distinguishable with the common colour-vision
deficiencies) and gives each curve its own line style as well, so that it also reads in grey-scale.
As in the paper's captions, the numerical solution is solid and the approximate one dashed.
Figures carry no parameters in their titles (the book's captions state them) and keep their
legends outside the data."""

import functools
import re
import sys
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
from cycler import cycler
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import PathCollection
from matplotlib.contour import ContourSet
from matplotlib.figure import Figure
from matplotlib.text import Text
from matplotlib.ticker import FuncFormatter, MaxNLocator
from matplotlib.transforms import Bbox

from .analytical import closed_form
from .paper import FIGURES

DPI = 300
"""Resolution of every raster image (PNG) the figures are drawn at, in dots per inch."""

COLORS = {"black": "#000000", "orange": "#E69F00", "sky blue": "#56B4E9", "green": "#009E73",
          "yellow": "#F0E442", "blue": "#0072B2", "vermillion": "#D55E00", "purple": "#CC79A7"}
"""The Okabe-Ito palette, safe for the common colour-vision deficiencies."""

CYCLE = [("#0072B2", "-"), ("#D55E00", (0, (5, 2))), ("#009E73", (0, (1, 1.3))),
         ("#CC79A7", (0, (6, 2, 1, 2))), ("#000000", (0, (3, 1, 1, 1, 1, 1))),
         ("#E69F00", (0, (8, 3)))]
"""(colour, line style) pairs in the order curves of one plot should take them."""

STYLE = {
    "figure.dpi": DPI, "savefig.dpi": DPI, "figure.facecolor": "white",
    "savefig.facecolor": "white", "axes.facecolor": "white", "font.size": 10,
    "axes.titlesize": "medium", "legend.fontsize": 9, "legend.frameon": False,
    "lines.linewidth": 1.2, "axes.grid": True, "axes.axisbelow": True, "grid.color": "0.9",
    "grid.linewidth": 0.6,
    "axes.prop_cycle": (cycler(color=[c for c, _ in CYCLE])
                        + cycler(linestyle=[s for _, s in CYCLE])),
    "svg.hashsalt": "appendage",  # deterministic SVG ids
}
"""Matplotlib settings of the book's figures; ``use_book_style()`` applies them globally."""

_SOLUTION_STYLE = {
    "numerical": dict(color=COLORS["blue"], linestyle="-", linewidth=0.9),
    "asymptotic": dict(color=COLORS["vermillion"], linestyle=(0, (5, 2)), linewidth=1.1),
    "bessel": dict(color=COLORS["green"], linestyle="none", marker="o", markersize=3.2,
                   markerfacecolor="none", markeredgewidth=0.9),
}
_DIFFERENCE = {
    "asymptotic - numerical": ("approximate − numerical (both approximations)",
                               dict(color=COLORS["black"], linestyle="-", linewidth=1.3)),
    "asymptotic - Bessel": ("approximate − exact Bessel (large-argument forms)",
                            dict(color=COLORS["vermillion"], linestyle=(0, (5, 2)), linewidth=1.3)),
    "Bessel - numerical": ("exact Bessel − numerical (neglected coupling)",
                           dict(color=COLORS["blue"], linestyle=(0, (1, 1.3)), linewidth=1.8)),
}

_EXTRA_STYLES = [dict(color=COLORS["purple"], linestyle=(0, (6, 2, 1, 2)), linewidth=1.5),
                 dict(color=COLORS["orange"], linestyle=(0, (8, 3)), linewidth=1.3)]


def use_book_style():
    """Apply ``STYLE`` to matplotlib, for a notebook's own figures, and, in IPython, check every
    figure shown (``install_figure_check``)."""
    plt.rcParams.update(STYLE)
    install_figure_check()


DISPLAY_WIDTH = 672
"""CSS pixels across which the book shows a figure: the width of the article column of
sphinx-book-theme in a 1280-px browser window (measured with Chromium in the built book; images
there have ``max-width: 100%`` and fill the column). The column is 768 px at 1400, 608 px at
1200 and 640 px at 960 (the theme's narrowest desktop columns, just above the breakpoints where
a sidebar folds away), so a text at the bound below shows at 8.1 px in a 1200-px window.
``tests/test_browser.py`` checks that every figure of the built book shows at least this wide."""

MIN_TEXT_PX = 9.0
"""Smallest size (CSS px, the font's em) of a figure's text as the book shows it. A CSS pixel is
1/96 in, so 9 px are 6.75 pt: about the smallest lettering journals accept in a figure at its
final size (6 to 7 pt), for a reader who reads the figure as closely as the prose around it
(16 px; the book's smallest text, code outputs and navigation, is 14 px, measured in Chromium).
At 9 px, DejaVu Sans's lower-case letters are 5 px tall (x-height 0.55 em). It is the bound of
the book's figure rules (issue 15)."""

_TEX_IN_PLAIN_TEXT = re.compile(r"[A-Za-z0-9)\]}][_^][A-Za-z0-9{(\-]|\\[A-Za-z]+")
_MATH_SEGMENT = re.compile(r"(?<!\\)\$.*?(?<!\\)\$")


def displayed_scale(fig, renderer=None):
    """CSS pixels per point at which the book shows ``fig``: saved at its dpi with
    ``bbox_inches="tight"`` (the inline backend's PNG, which myst-nb glues), the image is
    (tight width + 2 ``savefig.pad_inches``) x dpi pixels wide and the column shows it at
    ``DISPLAY_WIDTH`` CSS px, or at its own width if narrower."""
    renderer = renderer or _renderer(fig)
    width = fig.get_tightbbox(renderer).width + 2 * plt.rcParams["savefig.pad_inches"]
    return min(DISPLAY_WIDTH, width * fig.dpi) / (72.0 * width)


def _renderer(fig):
    if not hasattr(fig.canvas, "get_renderer"):
        FigureCanvasAgg(fig)
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def _drawn_texts(fig):
    """Draw ``fig`` and return (renderer, the non-empty texts the draw actually drew, in order):
    tick labels outside the view limits and hidden texts are not drawn, so not checked."""
    drawn = {}
    draw = Text.draw

    def recording(text, renderer):
        if text.get_visible() and text.get_text().strip():
            drawn.setdefault(id(text), text)
        return draw(text, renderer)

    Text.draw = recording
    try:
        renderer = _renderer(fig)
    finally:
        Text.draw = draw
    return renderer, list(drawn.values())


def _describe(text):
    return repr(text.get_text().replace("\n", " ")[:60])


def _crosses(points, box):
    """True if the polyline ``points`` ((N, 2) display coordinates, NaN breaks it) has a segment
    meeting the rectangle ``box`` (Liang-Barsky clipping, all segments at once)."""
    a, b = points[:-1], points[1:]
    keep = np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
    a, b = a[keep], b[keep]
    if not len(a):
        return _marks_in(points, box, 0.0)
    d = b - a
    t0, t1 = np.zeros(len(a)), np.ones(len(a))
    for axis, low, high in ((0, box.x0, box.x1), (1, box.y0, box.y1)):
        for p, q in ((-d[:, axis], a[:, axis] - low), (d[:, axis], high - a[:, axis])):
            with np.errstate(divide="ignore", invalid="ignore"):
                r = q / p
            t0 = np.where(p < 0, np.maximum(t0, r), t0)
            t1 = np.where(p > 0, np.minimum(t1, r), t1)
            t0 = np.where((p == 0) & (q < 0), 2.0, t0)
    return bool(np.any(t0 <= t1))


def _marks_in(points, box, radius):
    """True if a marker of ``radius`` (display px) at one of ``points`` overlaps ``box``."""
    x, y = np.asarray(points, float).T
    return bool(np.any((x >= box.x0 - radius) & (x <= box.x1 + radius)
                       & (y >= box.y0 - radius) & (y <= box.y1 + radius)))


def _data_paths(ax, renderer):
    """(artist, polylines, markers, areas) of what ``ax`` draws as data, in display coordinates:
    its lines (polylines) and their markers ((points, radius in px), or None), scatter points,
    line and contour collections and filled bands such as fill_between's (areas, as Paths); not
    a filled contour map, a patch or an image, on which texts may sit."""
    pixels = renderer.points_to_pixels(1.0)
    for line in ax.get_lines():
        if not line.get_visible():
            continue
        xy = line.get_transform().transform(np.column_stack(line.get_data()).astype(float))
        marker = line.get_marker() not in (None, "None", "none", "", " ")
        drawn = line.get_linestyle() not in ("None", "none", "", " ")
        yield (line, [xy] if drawn else [],
               (xy, line.get_markersize() * pixels / 2) if marker else None, [])
    for collection in ax.collections:
        if not collection.get_visible() or (isinstance(collection, ContourSet)
                                            and collection.filled):
            continue
        if isinstance(collection, PathCollection):   # scatter: markers at the offsets
            sizes = collection.get_sizes()
            radius = float(np.sqrt(sizes.max())) * pixels / 2 if len(sizes) else 0.0
            points = collection.get_offset_transform().transform(collection.get_offsets())
            yield collection, [], (points, radius), []
            continue
        paths = [collection.get_transform().transform_path(p) for p in collection.get_paths()]
        polylines = [poly for path in paths for poly in path.to_polygons(closed_only=False)]
        filled = len(collection.get_facecolor()) and np.any(collection.get_facecolor()[:, 3] > 0)
        yield collection, polylines, None, paths if filled else []


def _text_boxes(fig, texts, renderer):
    """(description, box, owner) of each legend and of each drawn text not inside a legend."""
    legends = [*fig.legends, *(ax.get_legend() for ax in fig.axes if ax.get_legend())]
    inside = set()
    boxes = []
    for legend in legends:
        if legend.get_visible():
            inside |= {id(t) for t in (*legend.get_texts(), legend.get_title())}
            first = next((t.get_text() for t in legend.get_texts()), "")
            boxes.append((f"the legend {first[:40]!r}…", legend.get_window_extent(renderer),
                          legend))
    boxes += [(f"the text {_describe(text)}", text.get_window_extent(renderer), text)
              for text in texts if id(text) not in inside]
    return boxes


def _artist_name(artist):
    """'the curve LABEL', or for an unlabelled line where it runs (an axhline, an axvline)."""
    label = artist.get_label()
    if label and not label.startswith("_"):
        return f"the curve {label!r}"
    if hasattr(artist, "get_data"):
        x, y = (np.asarray(v, float) for v in artist.get_data())
        if len(x) > 1 and np.ptp(x) == 0:
            return f"an unlabelled vertical line at x = {x[0]:.4g}"
        if len(y) > 1 and np.ptp(y) == 0:
            return f"an unlabelled horizontal line at y = {y[0]:.4g}"
    return f"an unlabelled {type(artist).__name__}"


def _crossings(ax, box, renderer, skip=()):
    """Sentences naming what ``ax`` draws as data across ``box`` (display coordinates), leaving
    out the artists whose own labels ``skip`` holds (ids: a contour's labels sit on it)."""
    problems = []
    for artist, polylines, marks, areas in _data_paths(ax, renderer):
        if set(map(id, getattr(artist, "labelTexts", []))) & set(skip):
            continue
        clip = artist.get_clip_box() if artist.get_clip_on() else None
        area = Bbox.intersection(box, clip) if clip is not None else box
        if area is None or area.width <= 0 or area.height <= 0:
            continue
        name = _artist_name(artist)
        if any(_crosses(p, area) for p in polylines) or any(
                path.contains_point(((area.x0 + area.x1) / 2, (area.y0 + area.y1) / 2))
                for path in areas):
            problems.append(f"{name} is drawn across")
        elif marks is not None and _marks_in(marks[0], area, marks[1]):
            problems.append(f"markers of {name} are drawn on")
    return problems


def _overlaps(fig, texts, renderer):
    return [f"{crossing} {description}" for description, box, owner
            in _text_boxes(fig, texts, renderer) for ax in fig.axes
            for crossing in _crossings(ax, box, renderer, skip=(id(owner),))]


def place_clear(text, positions):
    """Move the annotation ``text`` (placed at an offset from its ``xy``: ``textcoords="offset
    points"``) to the first of ``positions`` (values of ``xy``, in its own coordinates) where no
    curve, marker or band of its axes is drawn across it (the figure rules' test); returns True
    if one was found, else leaves it at the last and returns False. For a label placed after
    the curves, such as a marked time."""
    renderer = _renderer(text.figure)
    for position in positions:
        text.xy = position
        if not _crossings(text.axes, text.get_window_extent(renderer), renderer):
            return True
    return False


def _unlabelled_axes(fig, texts):
    """Panels whose x or y axis shows tick labels but has no label (on it or on an axis it
    shares)."""
    drawn = set(map(id, texts))
    problems = []
    for k, ax in enumerate(fig.axes):
        if not ax.get_visible() or not ax.axison or ax.get_label() == "<colorbar>":
            continue
        for letter, axis, shared in (("x", ax.xaxis, ax.get_shared_x_axes()),
                                     ("y", ax.yaxis, ax.get_shared_y_axes())):
            ticks = [t for t in axis.get_ticklabels(which="both") if id(t) in drawn]
            labelled = any(getattr(other, f"get_{letter}label")()
                           for other in shared.get_siblings(ax))
            if ticks and not labelled:
                title = ax.get_title(loc="left") or ax.get_title() or f"panel {k + 1}"
                problems.append(f"the {letter} axis of {title!r} has no label")
    return problems


def _plain_tex(text):
    """The TeX of ``text`` that matplotlib shows as typed (outside $...$), or ''."""
    raw = text.get_text()
    if text.get_usetex():
        return ""
    unescaped = re.sub(r"\\\$", "", raw)
    if unescaped.count("$") % 2:
        return "a lone $"
    plain = _MATH_SEGMENT.sub(" ", raw)
    found = _TEX_IN_PLAIN_TEXT.search(plain)
    return found.group(0) if found else ""


def figure_problems(fig):
    """What ``fig`` breaks of the book's figure rules, each as a sentence naming the offending
    text: a text (tick, label, legend, annotation, title) smaller than ``MIN_TEXT_PX`` as the
    book shows it (``displayed_scale``); a line, its markers, a line or contour collection or a
    filled band drawn across a text or a legend inside the axes; a panel axis with tick labels but
    no label; plain text that looks like TeX (``u_n``, ``L^2``, ``\\omega`` or a lone ``$``
    outside mathtext's ``$...$``); a figure drawn below ``DPI``. Returns a list (empty when
    ``fig`` passes)."""
    renderer, texts = _drawn_texts(fig)
    scale = displayed_scale(fig, renderer)
    problems = []
    if fig.dpi < DPI:
        problems.append(f"the figure is drawn at {fig.dpi:g} dpi, below {DPI}")
    for text in texts:
        size = text.get_fontsize() * scale
        if size < MIN_TEXT_PX - 1e-9:
            problems.append(f"the text {_describe(text)} shows at {size:.1f} px "
                            f"({text.get_fontsize():.3g} pt), below {MIN_TEXT_PX:g} px")
        tex = _plain_tex(text)
        if tex:
            problems.append(f"the text {_describe(text)} shows TeX as typed ({tex!r}): "
                            f"typeset it with mathtext ($...$) or write it in Unicode")
    problems += _overlaps(fig, texts, renderer)
    problems += _unlabelled_axes(fig, texts)
    return problems


def check_figure(fig, name=None):
    """Raise a ValueError listing ``figure_problems(fig)``, naming the figure by ``name`` (e.g.
    its glue name) or by its title and axis labels; return ``fig`` if it passes."""
    problems = figure_problems(fig)
    if problems:
        raise ValueError(f"figure {name or _figure_name(fig)} breaks the book's figure rules "
                         f"(appendage.figures.figure_problems):\n  " + "\n  ".join(problems))
    return fig


def _figure_name(fig):
    words = [fig.get_suptitle()] + [ax.get_title(loc="left") or ax.get_ylabel()
                                    for ax in fig.axes[:2]]
    return repr(" / ".join(w for w in words if w)[:80] or "without titles or labels")


def glue_figure(name, fig):
    """Check ``fig`` (``check_figure``), glue it under ``name`` for a ``{glue:figure}`` and close
    it in pyplot: a page's ``glue(name, fig, display=False)`` and ``plt.close(fig)`` in one."""
    from myst_nb import glue

    check_figure(fig, repr(name))
    glue(name, fig, display=False)
    plt.close(fig)


def install_figure_check(shell=None):
    """Make IPython check every matplotlib Figure it formats for display (``check_figure``):
    what a notebook shows or glues, by ``display``, ``glue`` or as a cell's value, fails its
    cell with the ValueError, during the book's execution and under nbval alike. Importing
    ``appendage.figures`` in an IPython kernel installs it, so that no page has to ask.
    (A pyplot figure a cell leaves open is shown by the inline backend after the cell, where
    the error is reported but does not fail the cell.) Returns True if installed."""
    if shell is None:
        ipython = sys.modules.get("IPython")
        shell = ipython.get_ipython() if ipython is not None else None
    if shell is None or not hasattr(shell, "display_formatter"):
        return False
    formatter = shell.display_formatter
    if getattr(formatter.format, "checks_figures", False):
        return True
    unchecked = formatter.format

    @functools.wraps(unchecked)
    def format(obj, *args, **kwargs):
        if isinstance(obj, Figure):
            check_figure(obj)
        return unchecked(obj, *args, **kwargs)

    format.checks_figures = True
    formatter.format = format
    return True


def _figure(width, height, **kwargs):
    return plt.subplots(figsize=(width, height), layout="constrained", dpi=DPI, **kwargs)


def detached_figure(width, height):
    """A constrained-layout figure of ``width`` × ``height`` inches outside pyplot's list: a
    notebook shows it only where it is glued or displayed (never at the end of the cell), and
    nothing needs to close it. It is made by pyplot and then closed, because pyplot's first figure
    sets up the inline backend whose PNG formatter a notebook uses (a bare ``Figure`` on a page
    that has drawn nothing else is glued as the text "<Figure ...>"); it keeps an Agg canvas, so
    that it draws and saves as any figure does."""
    fig = plt.figure(figsize=(width, height), layout="constrained", dpi=DPI)
    plt.close(fig)
    FigureCanvasAgg(fig)
    return fig


def _unmanaged_figure(width, height, **kwargs):
    """``detached_figure`` with its axes (``Figure.subplots``' keywords)."""
    fig = detached_figure(width, height)
    return fig, fig.subplots(**kwargs)


def _book_style(draw):
    """Run the figure function ``draw`` under ``STYLE``, whatever the global settings."""

    @functools.wraps(draw)
    def styled(*args, **kwargs):
        with plt.rc_context(STYLE):
            return draw(*args, **kwargs)

    return styled


def _equations(comparison):
    """(coupled equation, approximate deflection's equation) of the case: the paper's numbers."""
    case = comparison.case
    return case.system.equation_of_motion, closed_form(case).approximate or "—"


def _label(kind, comparison):
    coupled, deflection = _equations(comparison)
    n = comparison.numerical.f.shape[0]
    if kind == "numerical":
        return f"numerical solution of the coupled Eq. {coupled} (n = {n})"
    if kind == "asymptotic":
        return f"approximate solution, Eq. {deflection}"
    return "exact uncoupled (Bessel) solution"


def _ylabel(case):
    return f"{case.system.observed_point} (m)"


def _bessel_is_asymptotic(comparison):
    """True where the uncoupled closed form has no large-argument approximation (square case)."""
    t = comparison.bessel.t
    return np.array_equal(comparison.on(comparison.asymptotic, t), comparison.bessel.deflection)


def _sliding(values, width, reduce):
    """``reduce`` (np.max or np.min) of ``values`` over a centred window of ``width`` bins."""
    pad = width // 2
    edge = values[0], values[-1]
    padded = np.concatenate([np.full(pad, edge[0]), values, np.full(width - 1 - pad, edge[1])])
    return reduce(np.lib.stride_tricks.sliding_window_view(padded, width), axis=1)


def dense_bins(t, u, bins=600, period_bins=6, min_height=0.05):
    """Split the curve (``t``, ``u``) into ``bins`` equal time bins and mark those where it is too
    fast to draw as a line: where, within ``period_bins`` bins around the bin, it swings across the
    middle half of its local range three times or more (one and a half periods), and that range is
    at least ``min_height`` of its whole range. A slow curve with small fast ripples is left alone.

    Returns (edges, dense, low, high): the bin edges, a boolean mask of the dense bins, and the
    smallest and largest value of ``u`` around each bin (the envelope to draw there instead)."""
    t, u = np.asarray(t, float), np.asarray(u, float)
    edges = np.linspace(t[0], t[-1], bins + 1)
    index = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, bins - 1)
    starts = np.searchsorted(index, np.arange(bins + 1))
    height = u.max() - u.min()
    low, high = np.full(bins, np.nan), np.full(bins, np.nan)
    dense = np.zeros(bins, dtype=bool)
    half = period_bins // 2
    for k in range(bins):
        window = u[starts[max(k - half, 0)]:starts[min(k + period_bins - half, bins)]]
        if window.size == 0:
            continue
        low[k], high[k] = window.min(), window.max()
        swing = high[k] - low[k]
        if swing < min_height * height:
            continue
        side = np.where(window > high[k] - swing / 4, 1,
                        np.where(window < low[k] + swing / 4, -1, 0))
        side = side[side != 0]
        dense[k] = np.count_nonzero(np.diff(side)) >= 3
    known = ~np.isnan(low)
    for values in (low, high):
        values[~known] = np.interp(np.flatnonzero(~known), np.flatnonzero(known), values[known])
    # close gaps shorter than a window and drop stretches shorter than three, so that the band
    # neither flickers on and off nor cuts short gaps into a drawable line
    dense = _sliding(_sliding(dense.astype(int), period_bins, np.max), period_bins, np.min)
    dense = _sliding(_sliding(dense, 3 * period_bins, np.min), 3 * period_bins, np.max) > 0
    return edges, dense, low, high


def _draw(ax, t, u, style, label, bins, band):
    """Draw (t, u) as a line where it is resolved and as its envelope where it oscillates too fast:
    a tinted band if ``band``, else two thin lines of the curve's own style."""
    edges, dense, low, high = dense_bins(t, u, bins)
    index = np.clip(np.searchsorted(edges, t, side="right") - 1, 0, bins - 1)
    ax.plot(t, np.where(dense[index], np.nan, u), label=label, **style)
    if not dense.any():
        return
    centre = (edges[:-1] + edges[1:]) / 2
    # the band reaches the ends of the dense stretches, where the line takes over
    x = np.where(dense, centre, np.nan)
    if band:
        ax.fill_between(centre, low, high, where=dense, color=style["color"], alpha=0.3,
                        linewidth=0, label="its envelope, where it oscillates too fast to draw")
    else:
        thin = dict(style, linewidth=0.8)
        ax.plot(x, low, **thin)
        ax.plot(x, high, **thin)


def _legend(fig, ncol=2, handles=None, labels=None):
    """The figure's legend, below the axes (outside the data)."""
    args = () if handles is None else (handles, labels)
    fig.legend(*args, loc="outside lower center", ncol=ncol)


@_book_style
def paper_figure(comparison, title=True, bins=600):
    """The paper's figure for ``comparison.case``, drawn as the paper draws it: one panel of the
    tip (beam) or midpoint (tether) deflection against time, the numerical solution of the
    coupled equations solid and the paper's approximate solution dashed.

    Where the early oscillation is too fast to draw as a line (more than one period per
    ``period_bins`` of ``bins`` time bins), each curve is replaced by its envelope: a tinted band
    for the numerical solution, two thin dashed lines for the approximate one. ``title`` adds a
    short title naming the paper's figure (no parameters: the caption gives them)."""
    fig, ax = _figure(7.0, 3.6)
    for kind, band in (("numerical", True), ("asymptotic", False)):
        solution = getattr(comparison, kind)
        _draw(ax, solution.t, solution.deflection, _SOLUTION_STYLE[kind], _label(kind, comparison),
              bins, band)
    ax.set_xlim(comparison.t[0], comparison.t[-1])
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(_ylabel(comparison.case))
    _legend(fig)
    figure = FIGURES.get(comparison.case.name)
    if title and figure is not None:
        fig.suptitle(f"The paper's Fig. {figure.number} regenerated: {figure.title}")
    return fig


@_book_style
def zoom_figure(comparison, windows, markers=60):
    """The solutions of ``comparison`` in each time window of ``windows`` ((start, stop) pairs, one
    panel each): numerical solid, approximate dashed, and the exact uncoupled (Bessel) solution as
    open markers at (at most ``markers`` of) the times it was evaluated at. Where the Bessel form
    is the approximate solution itself (the square-linear case) it is not drawn twice, and the
    exact coupled Eq. 29 is never drawn: it coincides with the numerical solution."""
    fig, axes = _figure(7.0, 2.3 + 2.1 * len(windows), nrows=len(windows))
    axes = np.atleast_1d(axes)
    show_bessel = not _bessel_is_asymptotic(comparison)
    for k, (ax, (start, stop)) in enumerate(zip(axes, windows, strict=True)):
        for kind in ("numerical", "asymptotic"):
            s = getattr(comparison, kind)
            keep = (s.t >= start) & (s.t <= stop)
            ax.plot(s.t[keep], s.deflection[keep], label=_label(kind, comparison),
                    **_SOLUTION_STYLE[kind])
        if show_bessel:
            s = comparison.bessel
            keep = np.flatnonzero((s.t >= start) & (s.t <= stop))
            keep = keep[:: max(1, int(np.ceil(len(keep) / markers)))]
            ax.plot(s.t[keep], s.deflection[keep], label=_label("bessel", comparison),
                    **_SOLUTION_STYLE["bessel"])
        ax.set_xlim(start, stop)
        ax.set_xlabel("time t (s)")
        ax.set_ylabel(_ylabel(comparison.case))
        ax.set_title(f"({'abcdef'[k]}) {start:g} s to {stop:g} s", loc="left")
    _legend(fig, 2, *axes[0].get_legend_handles_labels())
    return fig


def _length_ticks(t, L, count=7, spacing=0.08):
    """Round lengths for a top axis over (``t``, ``L``): 1-2-5 values and linear ticks inside the
    range of L, at least ``spacing`` of the time range apart."""
    low, high = float(L.min()), float(L.max())
    decades = range(int(np.floor(np.log10(low))), int(np.ceil(np.log10(high))) + 1)
    candidates = {m * 10.0**k for k in decades for m in (1, 2, 5)}
    candidates |= set(MaxNLocator(count).tick_values(low, high))
    order = np.argsort(L)
    chosen, positions = [], []
    for value in sorted(v for v in candidates if low <= v <= high):
        x = float(np.interp(value, L[order], t[order]))
        if all(abs(x - p) >= spacing * (t[-1] - t[0]) for p in positions):
            chosen.append(value)
            positions.append(x)
    return chosen


def _length_axis(ax, comparison):
    """A top axis giving the length L at the times of the bottom axis."""
    t, L = comparison.numerical.t, comparison.numerical.length
    order = np.argsort(L)

    def to_length(x):
        return np.interp(x, t, L)

    def to_time(y):
        return np.interp(y, L[order], t[order])

    top = ax.secondary_xaxis("top", functions=(to_length, to_time))
    top.set_xticks(_length_ticks(t, L))
    top.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
    top.set_xlabel("length L (m)")
    return top


def _difference_curves(comparison, extra):
    """The curves of ``differences_figure``: (t, running max relative to the peak, label, style)."""
    t = comparison.t_sampled
    curves = []
    for key, error in comparison.errors().items():
        label, style = _DIFFERENCE[key]
        running = np.maximum.accumulate(error / comparison.peak)
        if not running.any() or any(np.array_equal(running, c[1]) for c in curves):
            continue
        if key == "Bessel - numerical" and _bessel_is_asymptotic(comparison):
            label = "approximate (= exact uncoupled) − numerical (neglected coupling)"
        curves.append((t, running, label, style))
    for (t_extra, values, label), style in zip(extra, _EXTRA_STYLES, strict=False):
        curves.append((t_extra, np.asarray(values, float), label, style))
    return curves


def _percent_tick(fraction, _=None):
    """A fraction as a percentage for a log axis: '0.01 %', or '$10^{-6}$ %' below that."""
    value = 100 * fraction
    if value >= 0.01 or value <= 0:
        return f"{value:g} %"
    return f"$10^{{{round(float(np.log10(value)))}}}$ %"


def _draw_differences(ax, comparison, curves, floor, levels):
    highest = floor
    for t_curve, values, label, style in curves:
        if np.nanmax(values) < floor:
            label = f"{label}: below {_percent_tick(floor)} throughout"
        ax.plot(t_curve, np.where(values >= floor, values, np.nan), label=label, **style)
        highest = max(highest, float(np.nanmax(values)))
    for level in levels:
        ax.axhline(level, color="0.55", linewidth=0.8, linestyle=(0, (2, 2)))
    ax.set_yscale("log")
    ax.set_ylim(floor, max(3 * highest, 2 * max(levels)))
    ax.yaxis.set_major_formatter(FuncFormatter(_percent_tick))
    ax.set_xlim(comparison.t_sampled[0], comparison.t_sampled[-1])
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("running max of |Δu|, % of peak |u|")
    _length_axis(ax, comparison)


@_book_style
def differences_figure(comparison, extra=(), floor=1e-4, levels=(0.01, 0.1)):
    """The differences between the solutions of ``comparison`` relative to the peak numerical
    deflection, as their running maximum over [0, t], on a log axis from ``floor`` up.

    A curve is drawn only where it is above ``floor`` (never along the axis floor). A difference
    that is identically zero is not drawn, and of two identical differences only the first is
    (the square-linear case, whose closed form has no large-argument approximation); the
    caption must say so. ``extra`` adds curves of the page's own, each (t, values, label), with
    values relative to the peak like the differences. Returns the matplotlib Figure."""
    curves = _difference_curves(comparison, extra)
    fig, ax = _figure(7.0, 3.3 + 0.2 * len(curves))
    _draw_differences(ax, comparison, curves, floor, levels)
    _legend(fig, 1)
    return fig


MARKS_PER_PERIOD = 8
"""Fewest markers per period of the fastest mode shown with which a form is drawn as markers:
fewer would alias (markers that sample an oscillation too coarsely trace a slower false one)."""


def zoom_windows(case, periods=3):
    """The windows (start, stop) of ``case``'s first and last ``periods`` periods of its slowest
    started mode (frozen frequency, ``envelopes.modal_frequency``), and the number of times to
    solve on in each for at least 32 per period of its fastest started mode (401 to 8001)."""
    from .envelopes import modal_frequency

    omega = modal_frequency(case, np.array([0.0, case.t_end]))[case.started]
    windows = []
    for k, (start, stop) in enumerate(((0.0, None), (None, case.t_end))):
        span = min(periods * 2 * np.pi / omega[:, k].min(), case.t_end / 2)
        count = int(np.clip(np.ceil(32 * span * omega[:, k].max() / (2 * np.pi)) + 1, 401, 8001))
        windows.append(((start, span) if k == 0 else (stop - span, stop), count))
    return windows


def _periods(case, t):
    """The shortest period (s) of a started mode of ``case`` at each time ``t``."""
    from .envelopes import modal_frequency

    return 2 * np.pi / modal_frequency(case, t)[case.started].max(axis=0)


def _bessel_marks(ax, t, u, period, label, most):
    """The exact uncoupled form (``t``, ``u``, a zoom's times) as open markers, every k-th time
    so that they fall 8 to 16 a ``period`` (the shortest of the times shown), or as a dotted line
    where that needs more than ``most`` markers; nothing where ``t`` is too coarse for
    ``MARKS_PER_PERIOD`` a period."""
    step = float(np.median(np.diff(t))) if len(t) > 1 else np.inf
    available = period / step
    if available < MARKS_PER_PERIOD:
        return
    stride = max(1, int(available // MARKS_PER_PERIOD))
    if len(t) / stride > most:
        style = dict(_SOLUTION_STYLE["bessel"], linestyle=(0, (1, 1.5)), marker="none",
                     linewidth=1.2)
        ax.plot(t, u, label=label, **style)
    else:
        ax.plot(t[::stride], u[::stride], label=label, **_SOLUTION_STYLE["bessel"])


def _draw_zoom(ax, case, solutions, window, labels, most=80):
    """Panel of the time ``window``: ``solutions`` {kind: Solution} numerical solid, asymptotic
    dashed and Bessel (if present) as markers that cannot alias (``_bessel_marks``)."""
    start, stop = window
    for kind in ("numerical", "asymptotic"):
        s = solutions[kind]
        keep = (s.t >= start) & (s.t <= stop)
        ax.plot(s.t[keep], s.deflection[keep], label=labels[kind], **_SOLUTION_STYLE[kind])
    bessel = solutions.get("bessel")
    if bessel is not None:
        keep = (bessel.t >= start) & (bessel.t <= stop)
        _bessel_marks(ax, bessel.t[keep], bessel.deflection[keep],
                      float(_periods(case, bessel.t[keep]).min()), labels["bessel"], most)
    ax.set_xlim(start, stop)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(_ylabel(case))


def _auto_floor(curves, floor):
    """``floor``, or if None, a decade below the smallest curve's largest value (at most 1e-4)."""
    if floor is not None:
        return floor
    peaks = [float(np.nanmax(values)) for _, values, _, _ in curves if np.nanmax(values) > 0]
    return min(1e-4, 10.0 ** (np.floor(np.log10(min(peaks))) - 1)) if peaks else 1e-4


@_book_style
def case_figure(comparison, zoom=None, title=None, floor=None, levels=(0.01, 0.1), bins=600,
                markers=150):
    """Any case at a glance (the command line's figure): (a) the deflection over the whole run,
    numerical solid (its envelope where too dense to draw), the asymptotic form dashed and the
    exact uncoupled (Bessel) form as open markers at (at most ``markers`` of) the sampled times,
    only where they fall ``MARKS_PER_PERIOD`` or more a period of the fastest started mode;
    with ``zoom`` = (windows, solutions), windows (start, stop) such as ``zoom_windows`` gives and
    ``solutions`` {"numerical", "asymptotic", "bessel" (None for the square-linear case)}:
    Solutions on times that resolve them, one panel per window, as the case pages' zooms; then
    the differences of ``differences_figure``, on a log axis from ``floor`` (default: a decade
    below the smallest difference's largest value, at most 1e-4). ``title``: the figure's title
    (the command line names the case). Returns the matplotlib Figure, outside pyplot (nothing
    needs to close it)."""
    curves = _difference_curves(comparison, ())
    windows = list(zoom[0]) if zoom else []
    layout = [["a"] * max(1, len(windows))] + ([[f"z{k}" for k in range(len(windows))]]
                                                if windows else []) + [["d"] * max(1, len(windows))]
    heights = [1.3] + ([0.9] if windows else []) + [1.0]
    fig = detached_figure(7.0, 6.6 + 2.6 * bool(windows) + 0.2 * len(curves))
    axes = fig.subplot_mosaic(layout, height_ratios=heights)
    top, bottom = axes["a"], axes["d"]
    labels = {kind: _label(kind, comparison) for kind in ("numerical", "asymptotic", "bessel")}
    for kind, band in (("numerical", True), ("asymptotic", False)):
        solution = getattr(comparison, kind)
        _draw(top, solution.t, solution.deflection, _SOLUTION_STYLE[kind], labels[kind], bins,
              band)
    case = comparison.case
    if not _bessel_is_asymptotic(comparison):
        s = comparison.bessel
        keep = np.flatnonzero(np.isin(s.t, comparison.t_sampled))
        keep = keep[:: max(1, int(np.ceil(len(keep) / markers)))]
        # markers only where they fall MARKS_PER_PERIOD or more a period of the fastest mode
        spacing = float(np.median(np.diff(s.t[keep]))) if len(keep) > 1 else np.inf
        keep = keep[_periods(case, s.t[keep]) >= MARKS_PER_PERIOD * spacing]
        if len(keep):
            top.plot(s.t[keep], s.deflection[keep], label=labels["bessel"],
                     **_SOLUTION_STYLE["bessel"])
    top.set_xlim(comparison.t[0], comparison.t[-1])
    top.set_xlabel("time t (s)")
    top.set_ylabel(_ylabel(case))
    top.set_title("(a) deflection", loc="left")
    for k, window in enumerate(windows):
        ax = axes[f"z{k}"]
        _draw_zoom(ax, case, zoom[1], window, labels)
        ax.set_title(f"({'bc'[k]}) {'first' if k == 0 else 'last'} periods", loc="left")
    handles = dict(zip(*reversed(top.get_legend_handles_labels()), strict=True))
    for k in range(len(windows)):
        for handle, label in zip(*axes[f"z{k}"].get_legend_handles_labels(), strict=True):
            handles.setdefault(label, handle)
    top.legend(list(handles.values()), list(handles), loc="upper left",
               bbox_to_anchor=(0.0, -0.22), ncol=1)
    floor = _auto_floor(curves, floor)
    _draw_differences(bottom, comparison, curves, floor, levels)
    bottom.set_title(f"({'bd'[bool(windows)]}) differences", loc="left", pad=28)
    bottom.legend(loc="upper left", bbox_to_anchor=(0.0, -0.22), ncol=1)
    if title:
        fig.suptitle(title)
    return fig


@_book_style
def solution_figure(case, solution, bins=600):
    """The deflection of one ``solution`` of ``case`` over the run (solid; its envelope where too
    dense to draw), for a case without a closed form. Returns the matplotlib Figure."""
    fig, ax = _figure(7.0, 3.6)
    n = solution.f.shape[0]
    coupled = case.system.equation_of_motion
    _draw(ax, solution.t, solution.deflection, _SOLUTION_STYLE["numerical"],
          f"numerical solution of the coupled Eq. {coupled} (n = {n})", bins, True)
    ax.set_xlim(solution.t[0], solution.t[-1])
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(_ylabel(case))
    _legend(fig)
    return fig


@_book_style
def series_figure(series, xlabel, ylabel, xscale="linear", yscale="log", xticks=None,
                  size=(6.4, 3.6)):
    """Curves with markers, one per item of ``series`` ({label: (x, y)}), in the order and styles
    of ``CYCLE``, with the legend above the axes (the cost figures of "Solving it fast"). Returns
    the matplotlib Figure, outside pyplot (nothing needs to close it)."""
    fig, ax = _unmanaged_figure(*size)
    for (label, (x, y)), (color, style) in zip(series.items(), CYCLE, strict=False):
        ax.plot(x, y, color=color, linestyle=style, marker="o", label=label)
    ax.set_xscale(xscale)
    ax.set_yscale(yscale)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if xticks is not None:
        ax.set_xticks(xticks)
    fig.legend(loc="outside upper center", ncol=2, frameon=False)
    return fig


_VALIDITY_LEVELS = (0.01, 0.05, 0.10)


@_book_style
def validity_figure(marked, offsets=None, nu_max=12.0, z_range=(0.1, 1e5)):
    """The map of where the asymptotic form holds: ε(ν, z) (``large_argument_error``) shaded
    beyond 1 %, 5 % and 10 % (contours labelled) over orders 0 to ``nu_max`` and arguments
    ``z_range`` (log axis), and each mode of each case of ``marked`` ({label: its ModeRanges, from
    ``studies.validity.mode_ranges``}) as a segment at its order from its smallest to its largest
    argument, moved by ``offsets`` ({label: Δν}) where two cases share their orders. Returns the
    matplotlib Figure, outside pyplot (nothing needs to close it)."""
    from .asymptotics import large_argument_error, threshold_argument

    offsets = offsets or {}
    nu_grid = np.linspace(0.0, nu_max, 241)
    z_grid = np.geomspace(*z_range, 451)
    epsilon = large_argument_error(nu_grid[:, None], z_grid[None, :])
    levels = _VALIDITY_LEVELS
    fig, ax = _unmanaged_figure(7.0, 4.6)
    ax.contourf(z_grid, nu_grid, epsilon, levels=[0.0, *levels, np.inf],
                colors=["white", "0.93", "0.84", "0.72"])
    lines = ax.contour(z_grid, nu_grid, epsilon, levels=levels, colors="0.35", linewidths=0.8,
                       linestyles=[(0, (1, 1.5)), (0, (4, 2)), "-"])
    orders = [mode.nu + offsets.get(label, 0.0) for label, modes in marked.items()
              for mode in modes]
    # the contour labels (about 1.5 orders tall) go at the highest order clear of the segments
    label_at = next((nu for nu in np.arange(nu_max - 0.8, 0.9, -0.1)
                     if all(abs(nu - y) >= 1.5 for y in orders)), nu_max - 0.8)
    ax.clabel(lines, fmt={lv: f"ε = {100 * lv:g} %" for lv in levels}, fontsize=9,
              manual=[(threshold_argument(label_at, lv), label_at) for lv in levels])
    for (label, modes), (color, style), marker in zip(marked.items(), CYCLE, "os^D",
                                                      strict=False):
        for k, mode in enumerate(modes):
            y = mode.nu + offsets.get(label, 0.0)
            ax.plot([mode.z_min, mode.z_max], [y, y], color=color, linestyle=style, linewidth=2.2,
                    marker=marker, markersize=4, label=label if k == 0 else None)
    ax.set_xscale("log")
    ax.set_xlabel("Bessel argument z")
    ax.set_ylabel("order ν")
    ax.set_xlim(z_grid[0], z_grid[-1])
    _legend(fig)
    return fig


def save_figure(fig, stem, formats=("png", "svg", "pdf")):
    """Write ``fig`` to ``stem``.png, .svg and .pdf (PNG at ``DPI``; SVG and PDF without a
    creation date, so that they are reproducible). Returns the paths written."""
    paths = []
    for suffix in formats:
        path = Path(f"{stem}.{suffix}")
        metadata = {"png": None, "svg": {"Date": None}, "pdf": {"CreationDate": None}}[suffix]
        with plt.rc_context({"svg.hashsalt": "appendage"}):
            fig.savefig(path, dpi=DPI, metadata=metadata)
        paths.append(path)
    return paths


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def sci(x, digits=1):
    """``x`` in scientific notation for prose: 1.8e-11 as '1.8 × 10⁻¹¹' (and 0 as '0')."""
    x = float(x)
    if x == 0:
        return "0"
    mantissa, exponent = f"{x:.{digits}e}".split("e")
    exponent = int(exponent)
    text = mantissa if exponent == 0 else f"{mantissa} × 10{str(exponent).translate(_SUPERSCRIPT)}"
    return text.replace("-", "−", 1) if text.startswith("-") else text


def below(x, bound, unit="", prose=False):
    """A quantity ``x`` at round-off level, or set by an adaptive controller, stated as a bound
    fixed in the page's code rather than printed with digits that vary between machines: '< 1e-11'
    (with ``unit``), or in prose 'less than 10⁻¹¹'. Raises AssertionError unless x < ``bound``."""
    if not float(x) < float(bound):
        raise AssertionError(f"{float(x):.3g} is not below the bound {float(bound):g} stated")
    return _bound("<", "less than", bound, unit, prose)


def above(x, bound, unit="", prose=False):
    """As ``below``, for a lower bound: '> 300', or in prose 'more than 300'. Raises
    AssertionError unless x > ``bound``."""
    if not float(x) > float(bound):
        raise AssertionError(f"{float(x):.3g} is not above the bound {float(bound):g} stated")
    return _bound(">", "more than", bound, unit, prose)


def _bound(symbol, words, bound, unit, prose):
    bound = float(bound)
    small_or_large = bound < 1e-3 or bound >= 1e5
    if prose:
        text = (sci(bound, 0).replace("1 × 10", "10") if small_or_large else f"{bound:,g}")
        return f"{words} {text}" + (f" {unit}" if unit else "")
    mantissa, exponent = f"{bound:.0e}".split("e")
    text = f"{mantissa}e{int(exponent)}" if small_or_large else f"{bound:g}"
    return f"{symbol} {text}" + (f" {unit}" if unit else "")


def percent(fraction, digits=1):
    """A fraction as a percentage for prose: 0.0354 as '3.5 %'."""
    return f"{100 * float(fraction):.{digits}f} %".replace("-", "−")


def number(x, digits=2):
    """A signed decimal for prose, with a true minus sign: -0.25 as '−0.25'."""
    return f"{float(x):.{digits}f}".replace("-", "−")


def moment(time, schedule=None, digits=0):
    """A time (s) for a table or prose, with the length there if ``schedule`` is given:
    '243 s (L = 63 m)'; None (an error that never crosses a level) is 'never'."""
    if time is None:
        return "never"
    text = f"{time:.{digits}f} s"
    return text if schedule is None else f"{text} (L = {float(schedule.length(time)):.0f} m)"


install_figure_check()   # in an IPython kernel (a page, nbval): every figure shown is checked
