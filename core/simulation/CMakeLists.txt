gw_core_module(simulation DEPS camera architecture perception)
