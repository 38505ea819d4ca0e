# base: what every module shares — errors with a place and exit codes.
pathcast_module(pathcast_base)
