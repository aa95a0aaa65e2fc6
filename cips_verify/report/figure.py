"""The figure of an HTML report: what a reviewer looks at first.

1-D specs: the coordinate against the time since the reset, with A and the robust region as
bands, the worst-case path from the reset (the full drift bound toward the nearest point
outside A), the trigger time t_r and the landing e(t_r) marked, and the trajectory when the spec
has one. 2-D specs: the plane, with A, the robust region, the reset, the worst-case path toward
the nearest point outside A (in the space's norm), the trigger and landing points on it and the
reachable ball at the landing. Above 2-D: the same drawn in the slice through the reset in the
plane of the two coordinates the worst case leaves along, and a table of the numbers. Axes carry
the spec's units.

A drawing, not a proof: regions are sampled on a grid in doubles, and in the plane each is one
vector path traced along the zero level of its constraints (marching squares), not a raster of
cells; the numbers printed beside the marks are the exact quantities of the report.
"""

from __future__ import annotations

from dataclasses import dataclass
from html import escape

import numpy as np
import sympy

from ..pipeline import Report
from ..model import Model
from ..foundation.numbers import show
from ..quantities.derive import takes_effect
from ..spec.types import S

WIDTH, HEIGHT, PAD, RIGHT = 860, 420, 56, 200  # RIGHT: the legend's column
GRID = 160  # samples per axis of a 2-D region
LETTER = 6.6  # the width of one character of a 12 px label, to keep labels apart
FILL = {"admissible": "#cfe3ff", "robust": "#8fd19e", "outside": "#ffffff", "off-domain": "#e5e5e5"}
INK = {"path": "#cf222e", "trigger": "#9a6700", "landing": "#8250df", "reset": "#1f2328", "trajectory": "#0969da"}


def _evaluator(expr: sympy.Expr, symbols: tuple[sympy.Symbol, ...]):
    """expr as a function of numpy arrays (its terms in doubles), or None if not polynomial."""
    try:
        poly = sympy.Poly(sympy.expand(expr), *symbols)
    except sympy.PolynomialError:
        return None
    terms = [(monom, float(sympy.N(c, 30))) for monom, c in poly.terms()]

    def value(*xs: np.ndarray) -> np.ndarray:
        total = np.zeros(np.broadcast(*xs).shape)
        for monom, c in terms:
            term = np.full(total.shape, c)
            for x, k in zip(xs, monom):
                term = term * x**k
            total = total + term
        return total

    return value


def _field(exprs: tuple[sympy.Expr, ...], symbols: tuple[sympy.Symbol, ...], *xs: np.ndarray) -> np.ndarray | None:
    """The least of the constraints' values (>= 0 exactly where all hold; its zero level is the
    region's edge), or None if one is not polynomial."""
    least = np.full(np.broadcast(*xs).shape, np.inf)
    for e in exprs:
        f = _evaluator(e, symbols)
        if f is None:
            return None
        least = np.minimum(least, f(*xs))
    return least + 1e-12  # the sampling's tolerance: a point on the edge is inside


def _inside(exprs: tuple[sympy.Expr, ...], symbols: tuple[sympy.Symbol, ...], *xs: np.ndarray) -> np.ndarray | None:
    least = _field(exprs, symbols, *xs)
    return None if least is None else least >= 0


def _crossing(a: float, b: float) -> float:
    """Where the linear interpolation from value a to value b (of opposite inside-ness) is 0, as
    a fraction of the way."""
    return min(max(a / (a - b), 0.0), 1.0) if a != b else 0.5


def contours(field: np.ndarray) -> list[list[tuple[float, float]]]:
    """The edge of {field >= 0} on a grid (rows are y, columns x) as closed loops of fractional
    (column, row) indices, by marching squares: each loop has the region on its left (outer edges
    counter-clockwise, holes clockwise, so the signed areas add up to the region's area). Beyond the
    grid counts as outside, so a region cut by the frame is closed along it; a saddle cell joins
    its inside corners when its centre is inside."""
    f = np.pad(np.asarray(field, dtype=float), 1, constant_values=-1.0)
    inside = f >= 0
    rows, cols = f.shape
    corners = ((0, 0), (0, 1), (1, 1), (1, 0))  # a cell's corners counter-clockwise (y up)
    edges = (("h", 0, 0), ("v", 0, 1), ("h", 1, 0), ("v", 0, 0))  # the edge after each corner
    ahead: dict[tuple, tuple] = {}
    where: dict[tuple, tuple[float, float]] = {}
    for r in range(rows - 1):
        for c in range(cols - 1):
            ins = [inside[r + dr, c + dc] for dr, dc in corners]
            if all(ins) or not any(ins):
                continue
            crossings: dict[int, tuple] = {}  # edge index -> the key of its crossing point
            for k in range(4):
                if ins[k] == ins[(k + 1) % 4]:
                    continue
                kind, dr, dc = edges[k]
                key = (kind, r + dr, c + dc)
                if key not in where:
                    lo, hi = sorted((corners[k], corners[(k + 1) % 4]))
                    t = _crossing(f[r + lo[0], c + lo[1]], f[r + hi[0], c + hi[1]])
                    where[key] = (c + lo[1] + t * (hi[1] - lo[1]) - 1, r + lo[0] + t * (hi[0] - lo[0]) - 1)
                crossings[k] = key
            exits = [k for k in crossings if ins[k]]  # the walk around the cell leaves the region here
            if len(exits) == 1:
                ahead[crossings[exits[0]]] = next(key for k, key in crossings.items() if not ins[k])
                continue
            centre = float(np.mean([f[r + dr, c + dc] for dr, dc in corners])) >= 0
            for k in exits:  # centre inside: an exit joins the next entry (across the centre), else the one before
                ahead[crossings[k]] = crossings[(k + 1) % 4 if centre else (k - 1) % 4]
    loops = []
    while ahead:
        key, loop = next(iter(ahead)), []
        while key in ahead:
            loop.append(where[key])
            key = ahead.pop(key)
        loops.append(loop)
    return loops


def signed_area(loop: list[tuple[float, float]]) -> float:
    """The shoelace area of a closed loop: positive counter-clockwise."""
    xs, ys = np.array([p[0] for p in loop]), np.array([p[1] for p in loop])
    return float(np.sum(xs * np.roll(ys, -1) - np.roll(xs, -1) * ys) / 2)


@dataclass(frozen=True, slots=True)
class Marks:
    """The exact times the figure marks, and the worst-case modulus they are read on."""

    tau: sympy.Expr | None  # tau*
    trigger: sympy.Expr | None  # t_r
    landing: sympy.Expr | None  # e(t_r)
    until: float  # the figure's last time (s)

    @staticmethod
    def of(report: Report) -> Marks:
        q, model = report.quantities, report.model
        tau = q.tau_star.crossing.exact if q.tau_star is not None and not q.tau_star.crossing.infinite else None
        trigger = q.trigger_time if q.trigger_time is not None and q.trigger_time >= 0 else None
        landing = takes_effect(model, trigger) if trigger is not None else None
        last = [float(sympy.N(t, 20)) for t in (tau, landing) if t is not None]
        return Marks(tau, trigger, landing, 1.3 * max(last) if last else 10 * float(model.blind_time))


def _exact_reach(report: Report, t: sympy.Expr) -> sympy.Expr:
    """w(t) of the binding constraint: the worst-case distance from the reset after t (correction E5:
    the constraint that sets tau*, else the first)."""
    q = report.quantities
    piece = report.model.pieces[q.tau_star.piece if q.tau_star is not None and q.tau_star.piece is not None else 0]
    return piece.modulus(t)


def _reach(model: Model, report: Report, t: float | sympy.Expr) -> float:
    return float(sympy.N(_exact_reach(report, sympy.Rational(t) if isinstance(t, float) else t), 20))


class Canvas:
    """Data coordinates -> SVG pixels, and the SVG elements drawn so far."""

    def __init__(self, x: tuple[float, float], y: tuple[float, float], labels: tuple[str, str]) -> None:
        self.x, self.y, self.labels = x, y, labels
        self.parts: list[str] = []  # the SVG elements, in drawing order
        self.taken: list[tuple[float, float, float, float]] = []  # the boxes of the labels placed so far

    def px(self, x: float, y: float) -> tuple[float, float]:
        sx = PAD + (x - self.x[0]) / (self.x[1] - self.x[0]) * (WIDTH - PAD - RIGHT)
        sy = HEIGHT - PAD - (y - self.y[0]) / (self.y[1] - self.y[0]) * (HEIGHT - 2 * PAD)
        return round(sx, 2), round(sy, 2)

    def rect(self, x0: float, y0: float, x1: float, y1: float, fill: str) -> None:
        (a, b), (c, d) = self.px(x0, y1), self.px(x1, y0)
        self.parts.append(
            f'<rect x="{a}" y="{b}" width="{round(c - a, 2)}" height="{round(d - b, 2)}" fill="{fill}" shape-rendering="crispEdges"/>'
        )

    def region(self, field: np.ndarray, x: tuple[float, float], y: tuple[float, float], fill: str) -> None:
        """{field >= 0}, sampled on a grid spanning x by y, as one path of its traced edges
        (fill-rule evenodd: a hole is a subpath inside another)."""
        rows, cols = field.shape
        dx, dy = (x[1] - x[0]) / (cols - 1), (y[1] - y[0]) / (rows - 1)
        subpaths = []
        for loop in contours(field):
            points = [self.px(x[0] + min(max(c, 0.0), cols - 1) * dx, y[0] + min(max(r, 0.0), rows - 1) * dy) for c, r in loop]
            subpaths.append("M" + "L".join(f"{a:.1f},{b:.1f}" for a, b in _corners(points)) + "Z")
        if subpaths:
            self.parts.append(f'<path d="{"".join(subpaths)}" fill="{fill}" fill-rule="evenodd"/>')

    def line(self, points: list[tuple[float, float]], colour: str, dash: str = "", width: float = 2) -> None:
        path = " ".join(f"{a},{b}" for a, b in (self.px(x, y) for x, y in points))
        extra = f' stroke-dasharray="{dash}"' if dash else ""
        self.parts.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="{width}"{extra}/>')

    def dot(self, x: float, y: float, colour: str, label: str, above: bool = True) -> None:
        a, b = self.px(x, y)
        right = a > PAD + 0.6 * (WIDTH - PAD - RIGHT)  # near the legend: the label goes to the left
        anchor, at = ("end", a - 8) if right else ("start", a + 8)
        base = self._free(at, b - 8 if above else b + 16, len(label) * LETTER, anchor, 1 if not above else -1)
        self.parts.append(
            f'<circle cx="{a}" cy="{b}" r="5" fill="{colour}"/>'
            f'<text x="{at}" y="{base}" fill="{colour}" font-size="12" '
            f'text-anchor="{anchor}">{escape(label)}</text>'
        )

    def _free(self, x: float, y: float, width: float, anchor: str, away: int) -> float:
        """The baseline nearest y (moving by a line in the direction `away`) where a label of
        this width overlaps none placed before; it is then taken."""
        left = x - width if anchor == "end" else x
        for _ in range(12):
            box = (left, y - 12, left + width, y + 3)
            if not any(box[0] < o[2] and o[0] < box[2] and box[1] < o[3] and o[1] < box[3] for o in self.taken):
                break
            y += 15 * away
        self.taken.append((left, y - 12, left + width, y + 3))
        return y

    def vertical(self, x: float, colour: str, label: str, row: int) -> None:
        self.line([(x, self.y[0]), (x, self.y[1])], colour, "5,4", 1.5)
        a, _ = self.px(x, self.y[1])
        self.parts.append(f'<text x="{a + 4}" y="{PAD - 8 - 14 * row}" fill="{colour}" font-size="12">{escape(label)}</text>')

    def svg(self, title: str, legend: list[tuple[str, str]]) -> str:
        ticks = []
        for tx in nice_ticks(*self.x):
            ax, _ = self.px(tx, self.y[0])
            ticks.append(f'<text x="{ax}" y="{HEIGHT - PAD + 16}" font-size="11" text-anchor="middle">{tx:g}</text>')
        for ty in nice_ticks(*self.y):
            _, by = self.px(self.x[0], ty)
            ticks.append(f'<text x="{PAD - 6}" y="{by + 4}" font-size="11" text-anchor="end">{ty:g}</text>')
        keys = "".join(
            f'<rect x="{WIDTH - RIGHT + 16}" y="{PAD + 4 + 16 * i}" width="12" height="12" fill="{colour}" stroke="#888"/>'
            f'<text x="{WIDTH - RIGHT + 34}" y="{PAD + 14 + 16 * i}" font-size="12">{escape(name)}</text>'
            for i, (name, colour) in enumerate(legend)
        )
        frame = (
            f'<rect x="{PAD}" y="{PAD}" width="{WIDTH - PAD - RIGHT}" height="{HEIGHT - 2 * PAD}" fill="none" stroke="#1f2328"/>'
        )
        axes = (
            f'<text x="{(WIDTH - RIGHT + PAD) / 2}" y="{HEIGHT - 12}" font-size="12" text-anchor="middle">{escape(self.labels[0])}</text>'
            f'<text x="14" y="{HEIGHT / 2}" font-size="12" text-anchor="middle" transform="rotate(-90 14 {HEIGHT / 2})">'
            f"{escape(self.labels[1])}</text>"
        )
        return (
            f'<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" '
            f'role="img" aria-label="{escape(title)}" font-family="system-ui, sans-serif">'
            f'<title>{escape(title)}</title><rect width="{WIDTH}" height="{HEIGHT}" fill="#ffffff"/>{"".join(self.parts)}{frame}{"".join(ticks)}{axes}{keys}</svg>'
        )


def _corners(loop: list[tuple[float, float]], within: float = 0.05) -> list[tuple[float, float]]:
    """A closed loop without the points that lie on the straight line through their neighbours
    (within `within` pixels): a polytope's edge or the frame is drawn by its two ends."""
    kept = [loop[0]]
    for k, (px, py) in enumerate(loop[1:], start=1):
        (ax, ay), (bx, by) = kept[-1], loop[(k + 1) % len(loop)]
        length = np.hypot(bx - ax, by - ay)
        if length == 0 or abs((bx - ax) * (py - ay) - (by - ay) * (px - ax)) / length > within:
            kept.append((px, py))
    return kept


def nice_ticks(lo: float, hi: float, most: int = 7) -> list[float]:
    """Round tick values inside [lo, hi]: multiples of 1, 2 or 5 times a power of ten, the
    finest step that gives at most `most` ticks (so an axis reads 0, 5, 10, not 3.43, 14.5)."""
    if not hi > lo:
        return [lo]
    power = 10.0 ** np.floor(np.log10((hi - lo) / most))
    for factor in (1, 2, 5, 10, 20, 50):
        step = factor * power
        first = np.ceil(lo / step) * step
        count = int(np.floor((hi - first) / step + 1e-9)) + 1
        if count <= most:
            return [float(round(first + k * step, 12)) + 0.0 for k in range(count)]
    return [lo, hi]


def _runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Maximal index ranges [i, j) where mask holds."""
    out, start = [], None
    for i, inside in enumerate([*mask, False]):
        if inside and start is None:
            start = i
        elif not inside and start is not None:
            out.append((start, i))
            start = None
    return out


def _region_fields(model: Model, report: Report, *axes: np.ndarray) -> dict[str, np.ndarray | None]:
    """Per region drawn, the field whose {>= 0} it is on the sample points (None: not drawn)."""
    symbols = model.symbols
    domain = _field(model.domain, symbols, *axes) if model.domain else None
    robust = report.quantities.robust_region
    return {
        "off-domain": None if domain is None else -domain,
        "admissible": _field(tuple(p.expr for p in model.pieces), symbols, *axes),
        "robust": None if robust is None else _field(robust, symbols, *axes),
    }


def _region_sets(model: Model, report: Report, *axes: np.ndarray) -> dict[str, np.ndarray | None]:
    return {name: None if f is None else f >= 0 for name, f in _region_fields(model, report, *axes).items()}


def _admissible_field(fields: dict[str, np.ndarray | None]) -> np.ndarray:
    """A's own entry of `_region_fields` or `_region_sets`: always drawn, never None."""
    found = fields["admissible"]
    if found is None:
        raise ValueError("the regions drawn lack A itself")
    return found


def _leaving(sets: dict[str, np.ndarray | None]) -> np.ndarray:
    """The sample points outside A and inside the space's domain: where the worst case can go."""
    off = sets["off-domain"]
    return ~_admissible_field(sets) & (~off if off is not None else True)


def _reset_of(model: Model) -> tuple[sympy.Rational, ...]:
    """The point the drawing starts from: `figure` draws a spec whose reset is a point (a reset
    set gets the table alone), so another caller asking with a set is a bug."""
    if model.reset_point is None:
        raise ValueError(f"{model.name}: a reset set has no single point to draw the worst case from")
    return model.reset_point


def axis_label(model: Model, k: int) -> str:
    """Coordinate k's name with the spec's unit for it, 'x (m)' (the bare name without one)."""
    name = model.symbols[k].name
    unit = dict(model.spec.space.units).get(name, "")
    return f"{name} ({unit})" if unit else name


def _nearest_outside(model: Model, reset: np.ndarray, points: list[np.ndarray], outside: np.ndarray) -> np.ndarray | None:
    """The sampled point outside A (inside the domain) nearest the reset in the space's norm."""
    if not outside.any():
        return None
    deltas = [p[outside] - r for p, r in zip(points, reset)]
    size = model.norm.magnitudes(deltas)
    k = int(np.argmin(size))
    return np.array([d[k] for d in deltas]) / size[k]  # a unit vector of the norm


def _one_dim(report: Report, marks: Marks) -> str:
    model = report.model
    point = _reset_of(model)
    reset = float(sympy.N(point[0], 20))
    reach = _reach(model, report, marks.until)
    lo, hi = reset - 1.25 * reach, reset + 1.25 * reach
    ys = np.linspace(lo, hi, 1200)
    sets = _region_sets(model, report, ys)
    canvas = Canvas((0.0, marks.until), (lo, hi), ("time since the reset (s)", axis_label(model, 0)))
    step = (hi - lo) / (len(ys) - 1)
    for name in ("admissible", "robust", "off-domain"):
        drawn = sets[name]
        if drawn is not None:
            for i, j in _runs(drawn):
                canvas.rect(0.0, ys[i] - step / 2, marks.until, ys[j - 1] + step / 2, FILL[name])
    outside = _leaving(sets)
    direction = _nearest_outside(model, np.array([reset]), [ys], outside)
    times = np.linspace(0.0, marks.until, 121)
    if model.trajectory is not None:
        path = [(t, float(sympy.N(model.trajectory[0].subs(S, sympy.Rational(t)), 20))) for t in times]
        canvas.line(path, INK["trajectory"], "2,3")
    if direction is not None:
        sign = float(direction[0])
        canvas.line([(t, reset + sign * _reach(model, report, t)) for t in times], INK["path"])
        _time_marks(canvas, model, report, marks, lambda t: reset + sign * _reach(model, report, t))
    canvas.dot(0.0, reset, INK["reset"], f"reset {show(point[0])}")
    legend = [("A", FILL["admissible"]), ("robust region", FILL["robust"]), ("worst case", INK["path"])]
    legend += [("trajectory", INK["trajectory"])] if model.trajectory is not None else []
    legend += [("outside the domain", FILL["off-domain"])] if model.domain else []
    return canvas.svg(f"{model.name}: {model.symbols[0].name} against time", legend)


def _time_marks(canvas: Canvas, model: Model, report: Report, marks: Marks, at) -> None:
    if marks.tau is not None:
        canvas.vertical(float(sympy.N(marks.tau, 20)), INK["reset"], f"tau* = {show(marks.tau)} s", 0)
    if marks.trigger is not None:
        t = float(sympy.N(marks.trigger, 20))
        canvas.vertical(t, INK["trigger"], f"trigger t_r = {show(marks.trigger)} s", 1)
        landing = float(sympy.N(marks.landing, 20))
        canvas.dot(landing, at(landing), INK["landing"], f"lands at e(t_r) = {show(marks.landing)} s", above=False)


def _two_dim(report: Report, marks: Marks, plane: tuple[int, int] = (0, 1)) -> str:
    """The plane of coordinates `plane` through the reset: the whole space in 2-D, a slice above
    (the other coordinates at the reset's values), A and the robust region cut by it."""
    model = report.model
    i, j = plane
    start = _reset_of(model)
    reset = np.array([float(sympy.N(v, 20)) for v in start])
    box = model.spec.sos.box if model.spec.sos is not None else None
    if box is not None:
        (x0, x1), (y0, y1) = [(float(box[k][0]), float(box[k][1])) for k in plane]
        span = max(x1 - x0, y1 - y0) * 0.1
        x0, x1, y0, y1 = x0 - span, x1 + span, y0 - span, y1 + span
    else:
        extent = 1.4 * _reach(model, report, marks.until)
        x0, x1, y0, y1 = reset[i] - extent, reset[i] + extent, reset[j] - extent, reset[j] + extent
    x0, x1, y0, y1 = _equal_aspect(x0, x1, y0, y1)
    xs, ys = np.meshgrid(np.linspace(x0, x1, GRID), np.linspace(y0, y1, GRID))
    points = [xs if k == i else ys if k == j else np.full(xs.shape, reset[k]) for k in range(len(reset))]
    fields = _region_fields(model, report, *points)
    canvas = Canvas((x0, x1), (y0, y1), (axis_label(model, i), axis_label(model, j)))
    for name in ("admissible", "robust", "off-domain"):
        drawn = fields[name]
        if drawn is not None:
            canvas.region(drawn, (x0, x1), (y0, y1), FILL[name])
    off = fields["off-domain"]
    outside = ~(_admissible_field(fields) >= 0) & (off < 0 if off is not None else True)
    direction = _nearest_outside(model, reset, points, outside)
    on = lambda p: (float(p[i]), float(p[j]))  # a point of the space drawn in the plane
    if model.trajectory is not None:
        times = np.linspace(0.0, marks.until, 121)
        canvas.line(
            [on([float(sympy.N(c.subs(S, sympy.Rational(t)), 20)) for c in model.trajectory]) for t in times],
            INK["trajectory"],
            "2,3",
        )
    if direction is not None and marks.landing is None:  # no exact horizons: the reach over one blind time
        blind = _reach(model, report, model.blind_time)
        canvas.line([on(reset), on(reset + blind * direction)], INK["path"])
        canvas.line(_ball(model, reset, blind, plane), INK["path"], "4,3", 1.2)
        canvas.dot(
            *on(reset + blind * direction),
            INK["path"],
            f"reach after dt + L_reg: r = {show(_exact_reach(report, model.blind_time))}",
        )
    if direction is not None and marks.landing is not None:
        far = _reach(model, report, marks.until)
        canvas.line([on(reset), on(reset + far * direction)], INK["path"])
        trigger, landing = _reach(model, report, marks.trigger), _reach(model, report, marks.landing)
        canvas.dot(*on(reset + trigger * direction), INK["trigger"], f"trigger t_r = {show(marks.trigger)} s")
        canvas.dot(*on(reset + landing * direction), INK["landing"], f"lands at e(t_r) = {show(marks.landing)} s", above=False)
        canvas.line(_ball(model, reset, landing, plane), INK["landing"], "4,3", 1.2)
    canvas.dot(*on(reset), INK["reset"], "reset " + ", ".join(show(v) for v in start))
    legend = [("A", FILL["admissible"]), ("robust region", FILL["robust"])]
    legend += [("worst case", INK["path"])] if direction is not None else []
    legend += [("outside the domain", FILL["off-domain"])] if model.domain else []
    names = [s.name for s in model.symbols]
    title = f"the plane of {names[i]} and {names[j]}"
    if len(names) > 2:
        rest = ", ".join(f"{names[k]} = {show(start[k])}" for k in range(len(names)) if k not in plane)
        title = f"the slice of {names[i]} and {names[j]} through the reset ({rest})"
    return canvas.svg(f"{model.name}: {title}", legend)


def worst_plane(report: Report, rays: int = 2000, seed: int = 0) -> tuple[int, int]:
    """The two coordinates along which the worst case leaves A: the largest two components of the
    sampled direction (in the space's norm) along which A ends nearest the reset; the first two if
    no sampled ray leaves A. A choice of what to draw, made in doubles."""
    model = report.model
    n = len(model.symbols)
    reset = np.array([float(sympy.N(v, 20)) for v in _reset_of(model)])
    directions = np.concatenate([np.eye(n), -np.eye(n), np.random.default_rng(seed).normal(size=(rays, n))])
    directions /= model.norm.magnitudes(directions.T)[:, None]
    radii = np.linspace(0.0, 1.4 * _reach(model, report, Marks.of(report).until), 240)
    points = reset[None, None, :] + radii[None, :, None] * directions[:, None, :]
    sets = _region_sets(model, report, *np.moveaxis(points, -1, 0))
    leaves = _leaving(sets)
    if not leaves.any():
        return (0, 1)
    first = np.where(leaves.any(axis=1), leaves.argmax(axis=1), len(radii))
    i, j = sorted(np.argsort(-np.abs(directions[int(np.argmin(first))]), kind="stable")[:2])
    return int(i), int(j)


def _equal_aspect(x0: float, x1: float, y0: float, y1: float) -> tuple[float, float, float, float]:
    """Widen one range so that a unit is as long on both axes (a disk is drawn round)."""
    per_x, per_y = (x1 - x0) / (WIDTH - PAD - RIGHT), (y1 - y0) / (HEIGHT - 2 * PAD)
    if per_x < per_y:
        grow = (per_y * (WIDTH - PAD - RIGHT) - (x1 - x0)) / 2
        return x0 - grow, x1 + grow, y0, y1
    grow = (per_x * (HEIGHT - 2 * PAD) - (y1 - y0)) / 2
    return x0, x1, y0 - grow, y1 + grow


def _ball(model: Model, centre: np.ndarray, radius: float, plane: tuple[int, int] = (0, 1)) -> list[tuple[float, float]]:
    """The norm ball cut by the plane through its centre: each direction of the plane scaled to
    norm `radius`."""
    angles = np.linspace(0, 2 * np.pi, 145)
    v = np.zeros((len(centre), len(angles)))
    v[plane[0]], v[plane[1]] = np.cos(angles), np.sin(angles)
    points = centre[:, None] + radius * v / model.norm.magnitudes(v)
    return [(float(points[plane[0], k]), float(points[plane[1], k])) for k in range(len(angles))]


def _table(report: Report, marks: Marks) -> str:
    model = report.model
    rows = [
        ("reset", ", ".join(f"{s.name} = {show(v)}" for s, v in zip(model.symbols, model.reset_point or ())) or "a reset set")
    ]
    rows += [(f"A: {p.constraint.text}", "") for p in model.pieces]
    if report.quantities.robust_region is not None:
        from ..foundation.numbers import constraint_text

        rows += [(f"robust region: {constraint_text(e)}", "") for e in report.quantities.robust_region]
    for label, value in (("tau*", marks.tau), ("trigger t_r", marks.trigger), ("lands at e(t_r)", marks.landing)):
        if value is not None:
            rows.append((label, f"{show(value)} s (worst-case distance from the reset {show(_exact_reach(report, value))})"))
    body = "".join(f"<tr><td>{escape(a)}</td><td>{escape(b)}</td></tr>" for a, b in rows)
    return (
        f'<table class="figure"><tr><th colspan="2">{len(model.symbols)}-D: the reset, the regions '
        f"and the worst case</th></tr>{body}</table>"
    )


def figure(report: Report) -> str:
    """The figure of one spec, with its caption: SVG in 1-D and 2-D; above 2-D the slice through
    the reset in the plane the worst case leaves along, and a table of the numbers."""
    model = report.model
    marks = Marks.of(report)
    if model.reset_point is None:
        return f"<figure>{_table(report, marks)}</figure>"
    missing = (
        ""
        if marks.landing is not None
        else (
            " The horizons are not exact here, so no trigger or landing is "
            "marked; the dashed ball is the reach over one blind time dt + L_reg."
        )
    )
    caption = (
        f"A (blue), the robust region A (-) r (green), the reset and the worst case from it at the full drift "
        f"bound toward the nearest point outside A, with the trigger t_r and the landing e(t_r) marked (regions "
        f"sampled in doubles; the numbers are exact).{missing}"
    )
    if len(model.symbols) == 1:
        return f"<figure>{_one_dim(report, marks)}<figcaption>{caption}</figcaption></figure>"
    if len(model.symbols) == 2:
        return f"<figure>{_two_dim(report, marks)}<figcaption>{caption}</figcaption></figure>"
    plane = worst_plane(report)
    names = [model.symbols[k].name for k in plane]
    return (
        f"<figure>{_two_dim(report, marks, plane)}<figcaption>The slice through the reset in the plane of "
        f"{names[0]} and {names[1]}, the coordinates the worst case leaves A along (the others held at the "
        f"reset's values); A and the robust region are cut by it and the worst case is the nearest point outside "
        f"A within the slice. {caption}</figcaption></figure><figure>{_table(report, marks)}</figure>"
    )
