gw_core_module(architecture DEPS common camera)
