"""The JSON Schemas of schemas/, as validators (draft 2020-12), for the tests of this folder."""

from __future__ import annotations

import functools
import json
from pathlib import Path

import jsonschema
import pytest

SCHEMAS = Path(__file__).resolve().parents[2] / "schemas"


@functools.cache
def validator(name: str) -> jsonschema.Draft202012Validator:
    """Checked against the metaschema once a session (35 ms each time: most of this folder's time)."""
    schema = json.loads((SCHEMAS / f"{name}.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def errors(name: str, instance: object) -> list[str]:
    """Every violation, as 'path: message' (empty when the instance validates)."""
    return [f"{e.json_path}: {e.message}" for e in validator(name).iter_errors(instance)]


@pytest.fixture(scope="session")
def schema_errors():
    return errors
