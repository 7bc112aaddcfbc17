"""Runs one pytest file for ctest (tests/python/CMakeLists.txt); exit 77 (skipped) where pytest
is missing: Debian's python3-pytest, tools/setup.sh test."""
import sys

try:
    import pytest
except ImportError:
    print(f"SKIP: pytest is not installed for {sys.executable} (apt-get install python3-pytest)")
    sys.exit(77)

sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", *sys.argv[1:]]))
