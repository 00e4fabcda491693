gw_core_module(alpha)
