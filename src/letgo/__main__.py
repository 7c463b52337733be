"""``python -m letgo``: the command line (see :mod:`letgo.cli`)."""

import sys

from letgo.cli import main

sys.exit(main())
