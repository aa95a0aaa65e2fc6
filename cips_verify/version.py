"""The version of cips-verify, in a module of its own so that the stages that record it (reports,
certificates, exports) import it without importing the package's top level back."""

__version__ = "0.1.0"
