"""I/O boundary: LIGGGHTS decks, the LIGGGHTS process, dump files. SI units."""
