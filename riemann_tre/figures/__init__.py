"""Figures in the paper's style, notebook views and the animation."""
