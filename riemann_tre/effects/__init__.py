"""The three effects: Delta phi, the tennis racket twist, the Dzhanibekov flip, the Monster flip."""
