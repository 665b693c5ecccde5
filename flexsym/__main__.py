"""``python -m flexsym``: the command line (the same as ``flexsym`` and ``python -m flexsym.cli``)."""
import sys

from .cli import main

sys.exit(main())
