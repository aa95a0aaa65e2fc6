"""Certificates: a file per spec that anyone can re-check without the code that wrote it.

    writer.py   check.Report -> certificate file (`cips-verify check --certificate(s)`)
    evidence.py closed facts for obligations decided by exact arithmetic

The file format, its digests, the freshness rule and the re-checker are trusted code and live in
the top-level package `cips_kernel`, which imports nothing of cips_verify.

This file imports nothing, so that importing the writer pulls in nothing it does not need.
"""
