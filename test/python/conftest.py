"""pytest setup for the tests of the report scripts (scripts/*.py): they import the scripts as modules.
Run with Debian's interpreter: /usr/bin/python3 -m pytest -q test/python (scripts/test does)."""
import os
import sys

SCRIPTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts")
sys.path.insert(0, os.path.abspath(SCRIPTS))

# The figures are drawn without a display.
os.environ.setdefault("MPLBACKEND", "Agg")
