"""Offline work on top of the core and IO: the evaluation and its reports, the replay of
recordings, plots, the timing benchmark and synthetic streams. Imports the core and IO, never
the simulator or the command line."""
