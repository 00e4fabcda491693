gw_core_module(polygon DEPS common)
