"""What a golden file pins of generated code: all of it, or its structure when an SDP made it.

A spec with SOS inner sets exports numbers that a floating-point SDP produced, rounded to exact
rationals. On another CPU (other SIMD paths or BLAS kernels) the solver's last bits differ, the
rounding lands on other grid points, and with it the inner polynomial's rationals, the scaled
integer coefficients of its evaluation, the proven margins, the thresholds and the hex literals
change, and so does the length of every comment line that quotes them (its wrapping). None of
that may be compared byte for byte. Such a file is compared by its `structure`:

- every comment is one line, its words joined by single spaces (a longer rational moves a line
  break of a wrapped comment, nothing else);
- every number is `#`: hex floats (0x1.8p+1), hex integers (Rust's f64::from_bits(0x...),
  itself `#`), decimals and integers with their exponents;
- the inner polynomial's text is `<polynomial>`: a sum of two or more monomials of which some
  coefficient is a fraction (the SDP's rationals; a polynomial the user gave, such as the
  admissible set's, has none and stays as written);
- the evaluation of a constraint whose threshold was proved by `erosion.sos` with a margin (the
  inner polynomial's tree of scaled integers) is `<evaluation>`, both in the threshold's comment
  and in the membership function that compares it with that threshold.

What is left is the printer's structure: which constants, tests, conjuncts, filters, locals and
functions there are, in which order, with which names, types and proofs named. The numbers are
held by the tests that run on each machine: the margin, boundary, build and sanitizer tests of
the same plan. Every other spec's code is compared byte for byte.
"""

from __future__ import annotations

import re

# a comment: C's /* ... */, or a run of Rust's ///, //! or // lines (one per line, same marker)
C_COMMENT = re.compile(r"/\*.*?\*/", re.S)
C_MARGIN = re.compile(r"\n[ \t]*\* ?")  # the ' * ' that starts each line of a C comment
RUST_COMMENT = re.compile(r"^([ \t]*)(///|//!|//)(?: (.*))?$((?:\n\1\2(?: .*)?$)*)", re.M)
NUMBER = re.compile(r"(?<![\w.])(?:0x[0-9a-fA-F]+(?:\.[0-9a-fA-F]*)?(?:p[-+]?\d+)?|\d+(?:\.\d+)?(?:[eE][-+]?\d+)?)")
FROM_BITS = re.compile(r"\bf(?:32|64)::from_bits\(#\)")
IDENT = r"[A-Za-z_]\w*"
MONOMIAL = rf"{IDENT}(?:\*\*#)?(?:\*{IDENT}(?:\*\*#)?)*"
TERM = rf"(?:#\*)?{MONOMIAL}(?:/#)?"
POLYNOMIAL = re.compile(rf"(?<![\w*/#])-?{TERM}(?: [-+] {TERM})+")
# a threshold's one-line comment (C, then Rust) and the name it documents
C_THRESHOLD = re.compile(r"/\* (?P<text>[^\n]*?proved by erosion\.sos[^\n]*?) \*/\n#define (?P<name>\w+) ")
RUST_THRESHOLD = re.compile(r"/// (?P<text>[^\n]*?proved by erosion\.sos[^\n]*?)\npub const (?P<name>\w+): ")
EVALUATION = re.compile(r"(?<=C computes ).*?(?= with \|computed - exact\|)")  # in a threshold's comment


def structure(text: str) -> str:
    """The text with every solver-derived number and polynomial masked (the module's rules)."""
    text = C_COMMENT.sub(lambda m: "/* " + " ".join(C_MARGIN.sub("\n", m.group()[2:-2]).split()) + " */", text)
    text = RUST_COMMENT.sub(_rust_comment, text)
    text = FROM_BITS.sub("#", NUMBER.sub("#", text))
    text = POLYNOMIAL.sub(lambda m: "<polynomial>" if "/#" in m.group() else m.group(), text)
    rounded = [
        found
        for pattern in (C_THRESHOLD, RUST_THRESHOLD)
        for found in pattern.finditer(text)
        if "proven margin" in found["text"] or "C computes" in found["text"]
    ]  # not an input compared exactly
    for found in rounded:
        text = text.replace(found["text"], EVALUATION.sub("<evaluation>", found["text"]))
        text = _mask_evaluation(text, found["name"])
    return text


def _rust_comment(m: re.Match) -> str:
    indent, marker = m.group(1), m.group(2)
    lines = [m.group(3) or ""] + [line.strip()[len(marker) :] for line in m.group(4).split("\n") if line.strip()]
    return f"{indent}{marker} " + " ".join(" ".join(lines).split())


def _mask_evaluation(text: str, name: str) -> str:
    """Each `(<expression> <= NAME)` or `>=` of the code (or the line's one comparison, without
    parentheses), its expression as `<evaluation>`."""
    out, start = [], 0
    for found in re.finditer(rf" (?:<=|>=) {re.escape(name)}\b", text):
        end = k = found.start()
        depth = 0
        while k > start and not (depth == 0 and text[k - 1] in "(\n"):  # back to what opens the comparison
            depth += {")": 1, "(": -1}.get(text[k - 1], 0)
            k -= 1
        while text[k] in " \t":
            k += 1
        out += [text[start:k], "<evaluation>"]
        start = end
    return "".join(out) + text[start:]
