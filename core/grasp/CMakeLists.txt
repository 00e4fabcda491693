gw_core_module(grasp DEPS perception)
