"""Stage 2 of the pipeline: Spec -> Model (exact sympy objects)."""

from .build import build
from .model import R, Model, Piece

__all__ = ["build", "Model", "Piece", "R"]
