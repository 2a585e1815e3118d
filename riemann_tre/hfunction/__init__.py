"""The h-function of Sup. Sec. III and its bounds."""
