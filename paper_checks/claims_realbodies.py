"""Claims of the certified atlas (realbodies): filled by issue 22; registers nothing yet."""
