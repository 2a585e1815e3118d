"""The ``riemann-tre`` command line."""
