import sys

from riemann_tre.cli.main import main

sys.exit(main())
