gw_core_module(execution DEPS grasp perception)
