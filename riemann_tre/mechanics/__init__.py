"""The free rigid body: bodies, Euler's equations, the reduced phase space, the twist map."""
