"""The foundation: precision, number conversion, results and errors."""
