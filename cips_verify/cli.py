"""The `cips-verify` command (placeholder until the pipeline lands)."""


def main() -> int:
    return 0
