gw_core_module(tracking DEPS grasp bspline)
