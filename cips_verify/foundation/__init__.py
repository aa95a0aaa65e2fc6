"""What every stage uses: the exception root and exit codes (errors), safe file reading and
writing (files), the two symbol namespaces (names) and exact numbers (numbers)."""
