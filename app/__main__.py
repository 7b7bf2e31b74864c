"""`python -m app`: the same command line as `lighting-explorer`."""
import sys

from app.cli import main

sys.exit(main())
