# pre-commit hooks of cips-verify (docs/how-to/ci-gate.md). In another
# repository's .pre-commit-config.yaml:
#   - repo: <this repository's URL>
#     rev: <a tag or commit>
#     hooks:
#       - id: cips-verify-check            # every changed spec is proved (or as specs/EXPECTED says)
#         args: [--expect, specs/EXPECTED]
#       - id: cips-verify-certificates     # certificates/ is up to date and re-checks
- id: cips-verify-check
  name: cips-verify check
  description: Prove every obligation of each changed spec; a refutation or an unknown fails the commit.
  entry: cips-verify check --no-timings
  language: python
  files: (^|/)specs/[^/]+\.ya?ml$
  require_serial: true
- id: cips-verify-certificates
  name: cips-verify certificates match the specs and re-check
  description: >-
    Regenerate certificates/ from specs/ (with specs/EXPECTED), fail when that changed a file
    (git add certificates/ and commit again), then re-check every certificate with z3 and cvc5.
  entry: >-
    sh -c 'cips-verify check specs/ --jobs 2 --expect specs/EXPECTED --certificates --no-timings
    && git diff --quiet -- certificates/
    && test -z "$(git ls-files --others --exclude-standard certificates/)"
    && cips-verify recheck certificates/*.json --expect specs/EXPECTED'
  language: python
  additional_dependencies: ["cvc5==1.4.2"]
  files: ^(specs/|certificates/)
  pass_filenames: false
  require_serial: true
