"""The checker's statements of the supplement's proof steps (placeholder until written)."""
