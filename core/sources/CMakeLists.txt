gw_core_module(sources DEPS camera architecture simulation)
