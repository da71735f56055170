"""Physics of one sphere hitting a flat wall through a linear spring-dashpot.

All functions are pure and vectorised over arrays of cases; SI units throughout.
"""
