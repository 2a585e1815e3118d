"""Claims of the certified atlas (thresholds): filled by issue 22; registers nothing yet."""
