"""Python.Pytest (ctest): runs pytest on tests/python/. Exits with pytest's status (any failed,
erroring or missing test fails the ctest test), or 77 (skipped), saying what to install, when a
Python package the tests need is missing: python3-pytest, python3-numpy."""
import sys

missing = []
for module, package in (("pytest", "python3-pytest"), ("numpy", "python3-numpy")):
    try:
        __import__(module)
    except ImportError:
        missing.append(package)
if missing:
    print("skipped: the Python tests need " + ", ".join(missing) +
          " (apt-get install " + " ".join(missing) + "; scripts/install-deps.sh test)")
    sys.exit(77)

import pytest  # noqa: E402

sys.exit(pytest.main(["-p", "no:cacheprovider", "-ra", "-v", sys.argv[1]]))
