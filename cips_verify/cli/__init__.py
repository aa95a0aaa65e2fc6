"""The command line: `cips-verify` and what every subcommand shares.

    main.py        the entry point: parses the command, runs it, prints one line per error
    arguments.py   this tool's argparse and its option types (seconds, counts)
    runner.py      many specs one after another or in worker processes, reported in input order
    interrupts.py  Ctrl-C, SIGTERM and a closed output pipe end the whole run and its children
    gate.py        the manifest of expected verdicts behind `--expect`

The stages' own subcommands (`export`, `simulate`, `synthesize`) keep their argument parsing with
their stage and import only `arguments` from here.
"""
