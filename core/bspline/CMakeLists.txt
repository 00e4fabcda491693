gw_core_module(bspline DEPS grasp common)
