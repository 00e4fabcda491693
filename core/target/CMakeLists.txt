gw_core_module(target DEPS camera grasp tracking)
