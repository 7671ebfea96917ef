"""``python -m gaitlab`` is the ``gaitlab`` command (:mod:`gaitlab.cli`)."""
import sys

from .cli import main

sys.exit(main())
