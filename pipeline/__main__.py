"""``python -m pipeline``: the pipeline's command line."""

import sys

from pipeline.cli.main import main

sys.exit(main())
