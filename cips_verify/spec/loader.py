"""Read a spec file: bytes -> text -> located YAML tree -> validated `Spec`.

The only exception that leaves this module is `SpecError`; a missing file, a FIFO or device
(refused before it is read: it would block forever), a file over `MAX_SPEC_BYTES`, a non-UTF-8
byte or a broken YAML line all become one line with the place and a fix, so the command line
can print it and exit with `ExitCode.INVALID`.
"""

from __future__ import annotations

import os

from ..foundation.errors import Location, SpecError, UsageError
from ..foundation.files import read_bytes
from .schema import build_spec
from .types import Spec
from .yaml_nodes import compose

MAX_SPEC_BYTES = 1_000_000  # a spec is a page of YAML; anything larger is a mistake


def load_spec_text(text: str, source: str = "<string>") -> Spec:
    """Parse and validate the text of a spec; `source` names it in messages and `Spec.source`."""
    if not isinstance(text, str):
        raise SpecError(
            f"expected the spec as text (str), got {type(text).__name__}",
            Location(source, 1, 1),
            None,
            "Decode the file as UTF-8 first, or use load_spec(path).",
        )
    if len(text) > MAX_SPEC_BYTES:
        raise SpecError(
            f"the spec is {len(text)} characters long, more than {MAX_SPEC_BYTES}",
            Location(source, 1, 1),
            None,
            "A spec is a short YAML file; check that this is the right file.",
        )
    return build_spec(compose(text, source), source)


def load_spec(path: str | os.PathLike[str]) -> Spec:
    """Read the spec file at `path` (UTF-8) and validate it."""
    source = os.fsdecode(os.fspath(path))
    try:
        data = read_bytes(path, MAX_SPEC_BYTES, "spec file")
    except UsageError as error:  # a FIFO, a device, a missing or oversized file: one line
        raise SpecError(str(error)) from None
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as error:
        before = data[: error.start]
        line = before.count(b"\n") + 1
        column = len(before) - (before.rfind(b"\n") + 1) + 1
        raise SpecError(
            f"the file is not valid UTF-8 (byte 0x{data[error.start]:02x})",
            Location(source, line, column),
            None,
            "Save the file as UTF-8.",
        ) from None
    return load_spec_text(text, source)
