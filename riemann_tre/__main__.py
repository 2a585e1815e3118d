"""``python -m riemann_tre`` runs the command line (``riemann-tre``)."""

import sys

from riemann_tre.cli.main import main

if __name__ == "__main__":  # importing the module (autodoc, pkgutil) must not run the CLI
    sys.exit(main())
