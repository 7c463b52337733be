"""Data in and out of the core: ROS message layouts, recordings (MCAP), sinks, the live
Foxglove view and force-sensor files. Imports the core, never the analysis, the simulator or
the command line."""
