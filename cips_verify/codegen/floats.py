"""IEEE 754 binary formats, exact rounding of rationals into them, and C hex literals.

The only place a float is born in cips-verify (numbers stay exact until the last step, and then are rounded toward the safe side). Every function works on
`Fraction`s, never on Python floats, so the same code serves binary64 (`double`) and binary32
(`float`, for MCUs with a single-precision FPU). A value is rounded *down* or *up* by exact
comparison, which is what a threshold needs: `gap >= 6.4` must compare against a double that
is >= 6.4, not the nearest one. Round-to-nearest-even is here too, because it is what the C
arithmetic does and the tests emulate it.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from typing import Literal

Direction = Literal["down", "up", "nearest"]


@dataclass(frozen=True, slots=True)
class FloatFormat:
    """A binary floating-point format: p significand bits, normal exponents emin..emax."""

    c_type: str  # "double" | "float"
    precision: int  # p, including the implicit bit
    emin: int
    emax: int
    suffix: str  # C literal suffix

    @property
    def unit_roundoff(self) -> Fraction:
        """u = 2^-p: |fl(a op b) - (a op b)| <= u |a op b| in the normal range, round to nearest."""
        return Fraction(1, 2**self.precision)

    @property
    def underflow(self) -> Fraction:
        """Half the smallest subnormal: the absolute error a product may have below the normal range."""
        return Fraction(1, 2 ** (self.precision - self.emin))

    @property
    def max_finite(self) -> Fraction:
        return Fraction(2**self.precision - 1) * Fraction(2) ** (self.emax - self.precision + 1)

    @property
    def quantum_exponent_min(self) -> int:
        """Exponent of the smallest subnormal: every float is an integer multiple of 2^this."""
        return self.emin - self.precision + 1


DOUBLE = FloatFormat("double", 53, -1022, 1023, "")
FLOAT = FloatFormat("float", 24, -126, 127, "f")
FORMATS = {"double": DOUBLE, "float": FLOAT}


def _exponent(q: Fraction) -> int:
    """floor(log2 q) for q > 0, exactly."""
    e = q.numerator.bit_length() - q.denominator.bit_length()
    if Fraction(2) ** e > q:
        e -= 1
    return e


def round_to(q: Fraction, fmt: FloatFormat, direction: Direction) -> Fraction:
    """The float of `fmt` nearest `q` in `direction`, as an exact Fraction.

    Raises OverflowError when the result would be infinite: a threshold at infinity is a bug in
    the caller, not something to print.
    """
    if q == 0:
        return Fraction(0)
    if q < 0:
        flipped: dict[Direction, Direction] = {"down": "up", "up": "down", "nearest": "nearest"}
        return -round_to(-q, fmt, flipped[direction])
    quantum = max(_exponent(q) - fmt.precision + 1, fmt.quantum_exponent_min)
    scaled = q / Fraction(2) ** quantum
    floor = scaled.numerator // scaled.denominator
    if direction == "down" or scaled == floor:
        m = floor
    elif direction == "up":
        m = floor + 1
    else:
        rest = scaled - floor
        m = floor + 1 if rest > Fraction(1, 2) or (rest == Fraction(1, 2) and floor % 2 == 1) else floor
    value = m * Fraction(2) ** quantum
    if value > fmt.max_finite:
        raise OverflowError(f"{q} is beyond the largest finite {fmt.c_type}")
    return value


def is_representable(q: Fraction, fmt: FloatFormat) -> bool:
    try:
        return round_to(q, fmt, "down") == q
    except OverflowError:
        return False


def hex_literal(f: Fraction, fmt: FloatFormat) -> str:
    """The exact C99 hex literal of a float value: 0x1.999999999999ap+2, -0x1p-3f, 0x0p+0.

    Normalised as `0x1.<hex>p<exp>` (the form `float.hex` prints), which C converts exactly.
    """
    if not is_representable(f, fmt):
        raise ValueError(f"{f} is not a {fmt.c_type}")
    if f == 0:
        return f"0x0p+0{fmt.suffix}"
    sign = "-" if f < 0 else ""
    f = abs(f)
    exponent = _exponent(f)
    mantissa = f / Fraction(2) ** exponent  # in [1, 2), a dyadic rational
    bits = 0
    while mantissa.denominator > 2**bits:
        bits += 1
    fraction = int((mantissa - 1) * 2**bits)
    digits = (bits + 3) // 4
    body = f".{fraction << (4 * digits - bits):0{digits}x}" if digits else ""
    return f"{sign}0x1{body}p{exponent:+d}{fmt.suffix}"
