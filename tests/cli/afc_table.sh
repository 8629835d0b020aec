#!/usr/bin/env bash
# The built-in AFC ROM table is exactly what its reconstruction script writes (docs/afc_rom_table.md):
# a hand edit of data/afc_rom_reconstructed.csv, or a script change without regenerating it, fails here.
set -euo pipefail
source "${2:-.}/tests/support/cli_test.sh"
$PY "$SRC/scripts/reconstruct_afc_table.py" --check --output "$SRC/data/afc_rom_reconstructed.csv"
