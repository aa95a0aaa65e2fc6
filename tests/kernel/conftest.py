"""The kernel's tests share the certificate tests' runners and paths: a check in this process or a
fresh one, a forger's re-signing, the committed certificates, a z3/cvc5 pair."""

from tests.certificates.conftest import CERTIFICATES, ROOT, SPECS, check_here, cli, load, obligation, pair, resign

__all__ = ["CERTIFICATES", "ROOT", "SPECS", "check_here", "cli", "load", "obligation", "pair", "resign"]
