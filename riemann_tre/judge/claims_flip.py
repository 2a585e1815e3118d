"""The checker's statements of the Monster flip, Fig. 8 and Sup. Sec. IV (placeholder)."""
