"""C (and Rust) identifiers for a spec: the prefix from its name, parameters from its coordinates.

Spec names and coordinates already start with a letter (the schema checks it), so making them
C-safe only needs '-' turned into '_' and a guard against words C or our headers own: a
coordinate called `int`, `bool` or `state` would otherwise not compile.
"""

from __future__ import annotations

from dataclasses import dataclass

# C99 keywords, the macros of the headers we include, and the names of our own parameters
TAKEN = frozenset(
    """
    auto break case char const continue default do double else enum extern float for goto if inline int
    long register restrict return short signed sizeof static struct switch typedef union unsigned void
    volatile while bool true false uint32_t state reset_tick
""".split()
)


# Rust's keywords (strict and reserved, 2021 edition), the crate's own items and parameter names
RUST_TAKEN = frozenset(
    """
    as break const continue crate else enum extern false fn for if impl in let loop match mod move mut pub ref
    return self Self static struct super trait true type unsafe use where while async await dyn abstract become
    box do final macro override priv typeof unsized virtual yield try union f32 f64 u32 bool Engine engine
    reset_tick request waiting
""".split()
)


@dataclass(frozen=True, slots=True)
class Names:
    prefix: str  # 'v2v_platoon': functions, types, files
    macro: str  # 'V2V_PLATOON': constants and the include guard
    parameters: tuple[str, ...]  # one C parameter per coordinate
    locals: tuple[str, ...]  # t_<coordinate>: the shifted input x_i - z_i

    def constant(self, suffix: str) -> str:
        return f"{self.macro}_{suffix}"


def names(spec_name: str, coordinates: tuple[str, ...], reserved: frozenset[str] = TAKEN) -> Names:
    prefix = spec_name.replace("-", "_").lower()
    macro = prefix.upper()
    taken = set(reserved)
    parameters = tuple(_fresh(c, taken, macro) for c in coordinates)
    locals_ = tuple(_fresh(f"t_{p}", taken, macro) for p in parameters)
    return Names(prefix, macro, parameters, locals_)


def _fresh(name: str, taken: set[str], macro: str) -> str:
    """`name`, with '_' appended until it clashes with nothing (and is no macro of ours)."""
    while name in taken or name.startswith(macro + "_"):
        name += "_"
    taken.add(name)
    return name
