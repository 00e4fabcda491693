gw_core_module(control DEPS camera)
