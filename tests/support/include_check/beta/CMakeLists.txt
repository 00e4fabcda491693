gw_core_module(beta DEPS alpha)
