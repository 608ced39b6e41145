"""The experiments layer: apps that plan, launch and collect many training runs (``reproduce``), above the
training app and the read-only analysis. Their grids are the sweep files of conf/sweep/ (``grids``)."""
