gw_core_module(camera DEPS common)
