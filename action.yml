# A composite GitHub Action: install cips-verify, check the specs against their manifest (and
# certificates/ for staleness), re-check the certificates with z3 and cvc5, upload SARIF so the
# verdicts show inline (docs/how-to/ci-gate.md). In a workflow:
#   permissions: {contents: read, security-events: write}
#   steps:
#     - uses: actions/checkout@v4
#     - uses: <this repository>@<tag or commit>
#       with: {specs: specs/, expect: specs/EXPECTED}
name: cips-verify
description: "Prove the safety obligations of CIPS specs, keep their certificates fresh, re-check them and upload SARIF."
inputs:
  specs:
    description: "Spec files or directories (space-separated)."
    default: specs/
  expect:
    description: "The manifest of expected verdicts (empty for none: everything must be proved)."
    default: specs/EXPECTED
  certificates:
    description: "The directory of committed certificates (empty to skip certificates and recheck)."
    default: certificates
  jobs:
    description: "Specs checked in parallel."
    default: "2"
  sarif:
    description: "Where to write the SARIF log."
    default: cips-verify.sarif
  upload-sarif:
    description: "Upload the SARIF log to code scanning (\"true\" or \"false\"; needs security-events write)."
    default: "true"
  python-version:
    description: "The Python to install cips-verify with."
    default: "3.11"
runs:
  using: composite
  steps:
    - uses: actions/setup-python@v5
      with:
        python-version: ${{ inputs.python-version }}
    - name: Install cips-verify
      shell: bash
      env:
        ACTION_PATH: ${{ github.action_path }}
      run: |
        python -m venv "$RUNNER_TEMP/cips-verify"
        "$RUNNER_TEMP/cips-verify/bin/pip" install --quiet "$ACTION_PATH[recheck]"
        echo "CIPS_VERIFY=$RUNNER_TEMP/cips-verify/bin/cips-verify" >> "$GITHUB_ENV"
    - name: Every spec gives its expected verdict, and the certificates are up to date
      id: check
      shell: bash
      env:
        SPECS: ${{ inputs.specs }}
        EXPECT: ${{ inputs.expect }}
        CERTIFICATES: ${{ inputs.certificates }}
        JOBS: ${{ inputs.jobs }}
        SARIF: ${{ inputs.sarif }}
      run: |
        set -u
        read -r -a specs <<< "$SPECS"
        options=(--jobs "$JOBS" --format sarif --output "$SARIF")
        if [ -n "$EXPECT" ]; then options+=(--expect "$EXPECT"); fi
        if [ -n "$CERTIFICATES" ]; then options+=(--certificates "$CERTIFICATES"); fi
        status=0
        "$CIPS_VERIFY" check "${specs[@]}" "${options[@]}" || status=$?
        if [ -n "$CERTIFICATES" ] && [ -n "$(git status --porcelain -- "$CERTIFICATES")" ]; then
          git status --short -- "$CERTIFICATES"
          echo "::error::$CERTIFICATES is stale: run 'cips-verify check ${SPECS} --certificates $CERTIFICATES' and commit"
          if [ "$status" = 0 ]; then status=1; fi
        fi
        exit "$status"
    - name: Re-check every certificate with z3 and cvc5
      if: inputs.certificates != ''
      shell: bash
      env:
        EXPECT: ${{ inputs.expect }}
        CERTIFICATES: ${{ inputs.certificates }}
      run: |
        set -u
        options=()
        if [ -n "$EXPECT" ]; then options+=(--expect "$EXPECT"); fi
        "$CIPS_VERIFY" recheck "$CERTIFICATES"/*.json "${options[@]}"
    - name: Upload the SARIF log
      if: always() && inputs.upload-sarif == 'true'
      uses: github/codeql-action/upload-sarif@v3
      with:
        sarif_file: ${{ inputs.sarif }}
