"""Prints 'N passed, N failed, N skipped' over all JUnit XML files in a folder."""
import os
import sys

# test/support: helpers of the tests, not in the installed bala package
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "test", "support"))

from junit_summary import main  # noqa: E402

sys.exit(main())
