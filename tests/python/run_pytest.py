"""Runs one test file with pytest; exit code 77 (ctest: skipped) when pytest is not installed."""
import sys

try:
    import pytest
except ImportError:
    print("pytest not installed (apt-get install python3-pytest): skipped")
    sys.exit(77)

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", *sys.argv[1:]]))
