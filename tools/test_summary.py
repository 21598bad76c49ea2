"""Prints 'N passed, N failed, N skipped' over all JUnit XML files in a folder."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))

from bala.test_summary import main

sys.exit(main())
