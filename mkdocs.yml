# The documentation site: `mkdocs build --strict` (tests/docs/test_site.py builds it in CI).
# MkDocs because the pages are the Markdown files of docs/ as they are, built from the repository
# with nothing else; Material for a site that reads well and searches offline; mkdocstrings to
# render the Python API from the docstrings, so the reference cannot drift from the code.
site_name: cips-verify
site_description: A formal verifier for Certified Information Persistence Systems
docs_dir: docs
strict: true
exclude_docs: |
  hooks.py
  notebook_v2v.py
hooks:
  - docs/hooks.py
theme:
  name: material
  font: false            # no fonts fetched from a CDN: the site works offline
  features:
    - navigation.sections
    - navigation.top
    - content.code.copy
    - search.highlight
markdown_extensions:
  - admonition
  - attr_list
  - tables
  - toc:
      permalink: true
  - pymdownx.highlight
  - pymdownx.superfences
plugins:
  - search
  - mkdocstrings:
      handlers:
        python:
          paths: [.]
          options:
            docstring_style: google
            show_source: false
            show_root_heading: true
            members_order: source
validation:
  links:
    not_found: warn
    anchors: warn
    unrecognized_links: warn
    absolute_links: warn
nav:
  - Home: index.md
  - Tutorial: tutorial.md
  - Theory:
      - The CIPS model: theory.md
      - Case studies, recomputed: case-studies.md
      - Table 1, reproduced: table1.md
  - Corrections:
      - corrections/index.md
      - E1 Latency in the erosion radius: corrections/e1.md
      - E2 The engine's mechanics: corrections/e2.md
      - E3 Moduli, not Lipschitz constants: corrections/e3.md
      - E4 Pointwise tubes: corrections/e4.md
      - E5 Composition: corrections/e5.md
      - E6 The regeneration axiom: corrections/e6.md
      - E7 Erosion forms: corrections/e7.md
      - E8 Boundary exit: corrections/e8.md
      - E9 Maximality and representation: corrections/e9.md
      - E10 Dominance and surrogates: corrections/e10.md
      - E11 Minimal sequence: corrections/e11.md
      - E12 Hierarchical bound: corrections/e12.md
  - How-to guides:
      - Non-convex sets and SOS: how-to/sos.md
      - Reset sets: how-to/reset-sets.md
      - Domains: how-to/domains.md
      - Per-constraint drift: how-to/per-constraint-drift.md
      - Chance constraints: how-to/stochastic.md
      - Dynamics: how-to/dynamics.md
      - Synthesis: how-to/synthesis.md
      - Simulation: how-to/simulation.md
      - Export to C: how-to/export-c.md
      - Export to Rust: how-to/export-rust.md
      - The CI gate: how-to/ci-gate.md
      - Fleets on a Dask cluster: how-to/fleets.md
  - Reference:
      - Spec format: reference/spec.md
      - Input limits: reference/limits.md
      - Obligations: reference/obligations.md
      - Theorems: reference/theorems.md
      - Command line: reference/cli.md
      - Exit codes: reference/exit-codes.md
      - Reports and schemas: reference/outputs.md
      - Certificates and the kernel: reference/certificates.md
      - Python API: reference/api.md
      - Code layout and tests: reference/development.md
